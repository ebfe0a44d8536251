# Tests beside the code: C++ (GoogleTest units and real-data tests) and Python.
add_subdirectory(Cxx)
add_subdirectory(Python)
