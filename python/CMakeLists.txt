# The Python module: _soc (pybind11) plus the pure-Python package around it, assembled in
# build/python/soc so that `PYTHONPATH=build/python python3 -c "import soc"` works.
find_package(Python 3 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

# NO_EXTRAS: pybind11's own LTO flags (-flto, one serial LTRANS pass) and stripping are replaced
# by CMake's interprocedural optimisation, which links in parallel (-flto=auto).
pybind11_add_module(_soc NO_EXTRAS src/module.cpp src/arguments.cpp src/core.cpp src/agents.cpp src/envs.cpp src/experiments.cpp)
# soc_sweep for soc.open_sweep's check of a store (inspect_store, soc/sweep/sweep.hpp); position-
# independent, as soc_core, to link into the module.
target_link_libraries(_soc PRIVATE soc::core soc_sweep)
set_target_properties(soc_sweep PROPERTIES POSITION_INDEPENDENT_CODE ON)
include(CheckIPOSupported)
check_ipo_supported(RESULT soc_ipo_supported OUTPUT soc_ipo_output LANGUAGES CXX)
if(soc_ipo_supported)
  set_target_properties(_soc PROPERTIES INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
endif()
set_target_properties(_soc PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/soc)
# The package's Python files beside the module; configure_file copies them again whenever they
# change (the build re-runs CMake), so the tests never see a stale copy.
foreach(file __init__.py envs.py gym.py)
  configure_file(soc/${file} ${PROJECT_BINARY_DIR}/python/soc/${file} COPYONLY)
endforeach()

if(SOC_BUILD_TESTS)
  # Gymnasium itself (not packaged by Debian 12) for the tests that check soc.gym against it: the
  # unmodified release in ../shared/vendor beside the source tree, on the tests' path only. Without
  # it those tests skip and say why (-rs prints the reason of every skip).
  set(soc_python_path "${PROJECT_BINARY_DIR}/python")
  set(soc_gymnasium "${PROJECT_SOURCE_DIR}/../shared/vendor/gymnasium-1.4.0")
  if(EXISTS "${soc_gymnasium}/gymnasium/__init__.py")
    get_filename_component(soc_gymnasium "${soc_gymnasium}" REALPATH)
    string(APPEND soc_python_path ":${soc_gymnasium}")
  endif()
  add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${soc_python_path};SOC_BIN=$<TARGET_FILE:soc>;SOC_SOURCE=${PROJECT_SOURCE_DIR}")
  # pip install . into a virtual environment (pyproject.toml, setup.py), then import soc from elsewhere.
  add_test(NAME python_pip COMMAND ${CMAKE_COMMAND} -E env SOC_BUILD=${PROJECT_BINARY_DIR}
           SOC_SOURCE=${PROJECT_SOURCE_DIR} bash ${PROJECT_SOURCE_DIR}/tests/install/pip_test.sh)
  set_tests_properties(python_pip PROPERTIES TIMEOUT 300 RESOURCE_LOCK soc_build_folder)
  # The notebook, executed cell by cell with nbclient in a fresh kernel.
  add_test(NAME python_notebook COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/install/notebook_test.py
           ${PROJECT_SOURCE_DIR}/examples/python/tour.ipynb)
  set_tests_properties(python_notebook PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SOC_DATA_DIR=${PROJECT_SOURCE_DIR};PYDEVD_DISABLE_FILE_VALIDATION=1")
  # The examples are tests too: they run and check what they print.
  add_test(NAME python_example_bandit COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/bandit.py)
  add_test(NAME python_example_maze
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/maze_steps.py
                   ${PROJECT_BINARY_DIR}/maze_steps.png)
  set_tests_properties(python_example_bandit python_example_maze PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SOC_DATA_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endif()

# cmake --install build --component python: the package into the interpreter's site-packages
# (or -DSOC_PYTHON_DIR=...), with the configurations and mazes it runs.
set(SOC_PYTHON_DIR "${Python_SITEARCH}" CACHE PATH "Where `cmake --install --component python` puts the soc package")
install(TARGETS _soc LIBRARY DESTINATION ${SOC_PYTHON_DIR}/soc COMPONENT python EXCLUDE_FROM_ALL)
install(FILES soc/__init__.py soc/envs.py soc/gym.py DESTINATION ${SOC_PYTHON_DIR}/soc COMPONENT python EXCLUDE_FROM_ALL)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs ${PROJECT_SOURCE_DIR}/data DESTINATION ${SOC_PYTHON_DIR}/soc/share
        COMPONENT python EXCLUDE_FROM_ALL)
