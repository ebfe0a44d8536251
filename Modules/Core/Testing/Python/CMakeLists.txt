# Python tests of PVG::Core through the pvgpython launcher (label "python").
pvg_add_python_test(Core TestStrokeSweepPipeline.py)
pvg_add_python_test(Core TestFilterErrorPipeline.py)
