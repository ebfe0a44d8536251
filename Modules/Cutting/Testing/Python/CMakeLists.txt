# Python tests of PVG::Cutting (label python).
pvg_add_python_test(Cutting TestMeshCut.py)
