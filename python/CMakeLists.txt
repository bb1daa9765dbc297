# The Python module cca_tracker (pybind11 over the public C++ API): NumPy
# arrays in and out, the GIL released while tracking. The package is laid out
# in <build>/python/cca_tracker (importable with PYTHONPATH=<build>/python)
# and installed into <prefix>/lib/python3/dist-packages/cca_tracker.
#
# The interpreter: Python3_EXECUTABLE when given, else the first python3 on
# PATH that has NumPy (Debian's python3-numpy), so that a pyenv or venv shim
# without it does not end up running the module and its tests.
if(NOT Python3_EXECUTABLE)
  string(REPLACE ":" ";" path_dirs "$ENV{PATH}")
  foreach(dir IN LISTS path_dirs)
    if(EXISTS "${dir}/python3")
      execute_process(COMMAND "${dir}/python3" -c "import numpy" RESULT_VARIABLE numpy_missing
                      OUTPUT_QUIET ERROR_QUIET)
      if(numpy_missing EQUAL 0)
        set(Python3_EXECUTABLE "${dir}/python3" CACHE FILEPATH "Python for the cca_tracker module and its tests")
        break()
      endif()
    endif()
  endforeach()
  if(NOT Python3_EXECUTABLE)
    message(WARNING "no python3 on PATH has NumPy (python3-numpy): the cca_tracker module will not run")
  endif()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(CCA_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the cca_tracker package, relative to the prefix")
set(package_dir ${CMAKE_BINARY_DIR}/python/cca_tracker)

# NO_EXTRAS: no link-time optimization, whose lto-wrapper notes -Werror (CI) need not meet.
pybind11_add_module(cca_tracker_python MODULE NO_EXTRAS bindings.cpp)
target_link_libraries(cca_tracker_python PRIVATE cca_tracker cca_warnings)
# The module finds libcca_tracker beside the package once installed.
file(RELATIVE_PATH module_to_libdir "/${CCA_PYTHON_INSTALL_DIR}/cca_tracker" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(cca_tracker_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  INSTALL_RPATH "$ORIGIN/${module_to_libdir}")
# The package's Python files: the module's face, and the Dask front end
# (python3 -m cca_tracker.distributed) with the task its workers run.
set(package_sources __init__.py distributed.py video_task.py)
foreach(source ${package_sources})
  configure_file(cca_tracker/${source} ${package_dir}/${source} COPYONLY)
endforeach()

if(CCA_INSTALL)
  install(TARGETS cca_tracker_python LIBRARY DESTINATION ${CCA_PYTHON_INSTALL_DIR}/cca_tracker COMPONENT python)
  list(TRANSFORM package_sources PREPEND cca_tracker/)
  install(FILES ${package_sources} DESTINATION ${CCA_PYTHON_INSTALL_DIR}/cca_tracker COMPONENT python)
endif()
