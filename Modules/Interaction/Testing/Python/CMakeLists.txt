# Python tests of PVG::Interaction through the pvgpython launcher (label "python").
pvg_add_python_test(Interaction TestStrokeStyle.py)
