# Included by apps/CMakeLists.txt (the generated source must be made in the folder of the target
# that compiles it). The replay page: esbuild bundles apps/viewer/src (three.js, urdf-loader, uPlot from
# node_modules, installed by `npm ci`, which scripts/setup runs and this build runs when
# node_modules is missing) into one IIFE script; embed_template.cmake inlines it into
# template.html and writes build/apps/replay_template.cc for the braver app.
set(VIEWER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
find_program(NPM_EXECUTABLE npm REQUIRED)
file(GLOB VIEWER_SOURCES CONFIGURE_DEPENDS ${VIEWER_DIR}/src/*.js)
set(VIEWER_BUNDLE ${CMAKE_CURRENT_BINARY_DIR}/replay.js)
set(VIEWER_STAMP ${VIEWER_DIR}/node_modules/.package-lock.json)
add_custom_command(
  OUTPUT ${VIEWER_STAMP}
  COMMAND ${NPM_EXECUTABLE} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${VIEWER_DIR}
  DEPENDS ${VIEWER_DIR}/package.json ${VIEWER_DIR}/package-lock.json
  COMMENT "npm ci in apps/viewer (three, urdf-loader, uplot, esbuild)")
add_custom_command(
  OUTPUT ${VIEWER_BUNDLE}
  COMMAND ${VIEWER_DIR}/node_modules/.bin/esbuild ${VIEWER_DIR}/src/main.js --bundle --format=iife --minify
          --loader:.css=text --log-level=warning --outfile=${VIEWER_BUNDLE}
  WORKING_DIRECTORY ${VIEWER_DIR}
  DEPENDS ${VIEWER_SOURCES} ${VIEWER_STAMP}
  COMMENT "esbuild: the replay page bundle")
set(REPLAY_TEMPLATE_CC ${CMAKE_CURRENT_BINARY_DIR}/replay_template.cc)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/replay_template.cc
  COMMAND ${CMAKE_COMMAND} -DTEMPLATE=${VIEWER_DIR}/template.html -DBUNDLE=${VIEWER_BUNDLE}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/replay_template.cc -P ${VIEWER_DIR}/cmake/embed_template.cmake
  DEPENDS ${VIEWER_BUNDLE} ${VIEWER_DIR}/template.html ${VIEWER_DIR}/cmake/embed_template.cmake
  COMMENT "embedding the replay page into the braver app")
