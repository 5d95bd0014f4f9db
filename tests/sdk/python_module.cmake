# The installed Python module, with only the prefix on PYTHONPATH (no build tree, no
# LD_LIBRARY_PATH, no TUNER_PLUGIN_PATH): it is imported from the prefix, loads the installed
# libtuner-core.so through its RPATH and finds the installed plugins beside it.
include(${CMAKE_CURRENT_LIST_DIR}/sdk_common.cmake)

set(script [=[
import json, tuner
report = tuner.tune(controller="lqr", optimizer="pso", iterations=1, population=4, quiet=True)
print(json.dumps({"file": tuner.__file__, "listing": tuner.plugins(),
                  "status": report["status"]}))
]=])
file(WRITE ${SDK_WORK}/python_module.py "${script}")
sdk_run(OUT out COMMAND ${CMAKE_COMMAND} -E chdir ${SDK_WORK}
        ${CMAKE_COMMAND} -E env PYTHONPATH=${SDK_PREFIX}/${SDK_PYTHON_DIR}
        ${SDK_PYTHON} python_module.py)
string(JSON file GET "${out}" file)
file(REAL_PATH "${file}" file)
file(REAL_PATH "${SDK_PREFIX}/${SDK_PYTHON_DIR}/tuner/__init__.py" expected)
sdk_expect("${file}" "${expected}" "the imported tuner package")
string(JSON status GET "${out}" status)
sdk_expect("${status}" completed "a tuning run of the installed module")
string(JSON listing GET "${out}" listing)
string(JSON warnings LENGTH "${listing}" warnings)
sdk_expect("${warnings}" 0 "warnings of the installed module")
sdk_find_plugin(JSON "${listing}" NAME lqr KIND controller OUT unused)
string(JSON count LENGTH "${listing}" plugins)
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON path GET "${listing}" plugins ${i} path)
  get_filename_component(folder "${path}" DIRECTORY)
  file(REAL_PATH "${folder}" folder)
  file(REAL_PATH "${SDK_PREFIX}/${SDK_LIBDIR}/tuner/plugins" expected)
  sdk_expect("${folder}" "${expected}" "the folder of plugin ${path}")
endforeach()
