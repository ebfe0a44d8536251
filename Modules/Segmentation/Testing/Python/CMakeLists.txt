# Python tests of PVG::Segmentation (label python).
pvg_add_python_test(Segmentation TestCatcherPipeline.py)
