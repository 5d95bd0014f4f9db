# Whether to build the Python module (python/): TUNER_WITH_PYTHON is AUTO (the default: built when
# Python 3's development files, NumPy and pybind11 are found, skipped with a message otherwise),
# ON (their absence is an error) or OFF. Sets TUNER_PYTHON_MODULE to what was decided.
set(TUNER_WITH_PYTHON AUTO CACHE STRING
  "Build the Python module: AUTO (when pybind11, python3-dev and NumPy are found), ON or OFF")
set_property(CACHE TUNER_WITH_PYTHON PROPERTY STRINGS AUTO ON OFF)

# Debian's interpreter rather than the first python3 on PATH: a pyenv or virtualenv python3 there
# may be another version than python3-dev's headers, and lack NumPy, SciPy and pytest. Every
# find_package(Python3) of the build (the tests' too) starts from this hint.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python 3 interpreter")
endif()

set(TUNER_PYTHON_MODULE OFF)
if(TUNER_WITH_PYTHON STREQUAL "AUTO" OR TUNER_WITH_PYTHON)
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(TUNER_PYTHON_MODULE ON)
  else()
    set(missing "")
    foreach(part Interpreter Development.Module NumPy)
      if(NOT Python3_${part}_FOUND)
        list(APPEND missing "Python3 ${part}")
      endif()
    endforeach()
    if(NOT pybind11_FOUND)
      list(APPEND missing pybind11)
    endif()
    list(JOIN missing ", " missing)
    set(hint "tools/setup.sh installs pybind11-dev, python3-dev and python3-numpy")
    if(TUNER_WITH_PYTHON STREQUAL "AUTO")
      message(STATUS "tuner: the Python module is not built (not found: ${missing}; ${hint})")
    else()
      message(FATAL_ERROR "TUNER_WITH_PYTHON is ${TUNER_WITH_PYTHON}, but not found: ${missing} "
                          "(${hint})")
    endif()
  endif()
endif()
