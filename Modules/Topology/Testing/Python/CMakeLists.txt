# Python tests of PVG::Topology (label python).
pvg_add_python_test(Topology TestContourTopology.py)
