# Python tests of PVG::Rendering through the pvgpython launcher (label "python").
pvg_add_python_test(Rendering TestVolumeScenePython.py)
