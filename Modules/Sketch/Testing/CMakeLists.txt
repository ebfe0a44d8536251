# Tests beside the code: C++ (GoogleTest units, image regression) and Python.
add_subdirectory(Cxx)
add_subdirectory(Python)
