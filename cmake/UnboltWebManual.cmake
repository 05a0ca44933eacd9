# The web manual's page (model/web_manual.h) as :/unbolt/web/<name>: the template, the style and
# the tool icons always; the script, the page's code bundled with three.js by esbuild into one
# classic script, only where `npm ci` has filled resources/web/node_modules (the pinned versions
# of package-lock.json). Without it the rest builds and the export says what is missing.
set(_web_source ${PROJECT_SOURCE_DIR}/resources/web)
set(_web_build ${CMAKE_CURRENT_BINARY_DIR}/web)
set(_web_modules ${_web_source}/node_modules)
set(_web_files ${_web_source}/index.html ${_web_source}/manual.css)
set_source_files_properties(${_web_source}/index.html PROPERTIES QT_RESOURCE_ALIAS index.html)
set_source_files_properties(${_web_source}/manual.css PROPERTIES QT_RESOURCE_ALIAS unbolt-manual.css)
foreach(_tool unscrew screw lift push pull hex_key screwdriver hammer wrench)
  set(_icon ${PROJECT_SOURCE_DIR}/resources/tools/${_tool}.svg)
  set_source_files_properties(${_icon} PROPERTIES QT_RESOURCE_ALIAS tools/${_tool}.svg)
  list(APPEND _web_files ${_icon})
endforeach()

find_program(UNBOLT_NODE NAMES node nodejs)
if(UNBOLT_NODE AND EXISTS ${_web_modules}/three/package.json AND EXISTS ${_web_modules}/esbuild/package.json)
  file(GLOB _web_scripts CONFIGURE_DEPENDS ${_web_source}/src/*.js)
  add_custom_command(
    OUTPUT ${_web_build}/unbolt-manual.js
    COMMAND ${UNBOLT_NODE} ${_web_source}/bundle.mjs ${_web_build}/unbolt-manual.js
    DEPENDS ${_web_scripts} ${_web_source}/bundle.mjs ${_web_source}/package-lock.json
    WORKING_DIRECTORY ${_web_source}
    COMMENT "Bundling the web manual's script with three.js"
    VERBATIM)
  configure_file(${_web_modules}/three/LICENSE ${_web_build}/three-LICENSE.txt COPYONLY)
  set_source_files_properties(${_web_build}/unbolt-manual.js PROPERTIES GENERATED TRUE)
  list(APPEND _web_files ${_web_build}/unbolt-manual.js ${_web_build}/three-LICENSE.txt)
  # A later `npm ci` of other versions configures again.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_web_source}/package-lock.json)
else()
  message(STATUS "Web manual: no three.js in ${_web_modules} (run \"npm ci\" there): its export is left out")
  # An `npm ci` later (it adds node_modules to the folder) configures again.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_web_source})
endif()
qt_add_resources(unbolt_model unbolt_web_manual
  PREFIX /unbolt/web
  BASE ${_web_build}
  FILES ${_web_files}
)
