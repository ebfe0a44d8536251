# Python tests of PVG::Sketch (label python).
pvg_add_python_test(Sketch TestSketchModel.py)
