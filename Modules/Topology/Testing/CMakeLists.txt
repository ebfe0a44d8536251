# Tests beside the code: C++ (GoogleTest units and the real-data test) and Python.
add_subdirectory(Cxx)
add_subdirectory(Python)
