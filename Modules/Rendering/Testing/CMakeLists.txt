# Tests beside the code: C++ (GoogleTest units and VTK regression images) and Python.
add_subdirectory(Cxx)
add_subdirectory(Python)
