# Python tests of PVG::Segmentation (label python).
