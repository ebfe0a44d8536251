# Python tests of PVG::TextureSynthesis (label python).
pvg_add_python_test(TextureSynthesis TestTextureSynthesis.py)
