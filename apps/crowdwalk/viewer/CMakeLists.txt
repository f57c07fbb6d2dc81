# crowdwalk_viewer: the replay page and the still figure of a run directory, used by
# `crowdwalk view` and `crowdwalk run --html` (an app-level library, not part of the exported
# package). The page template (viewer.html, viewer.css, viewer.js) is embedded into the library
# at build time as raw string literals (embed_assets.cmake), so the program needs no data files.
set(_viewer_assets ${CMAKE_CURRENT_SOURCE_DIR}/viewer.html ${CMAKE_CURRENT_SOURCE_DIR}/viewer.css
                   ${CMAKE_CURRENT_SOURCE_DIR}/viewer.js)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${_viewer_assets} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the viewer page template")

add_library(crowdwalk_viewer STATIC run_data.cpp viewer_page.cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
target_include_directories(crowdwalk_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(crowdwalk_viewer PUBLIC crowdwalk::core crowdwalk::sim PRIVATE nlohmann_json::nlohmann_json crowdwalk_warnings)
# The still figure's script: in the source tree, or installed beside the program (share/crowdwalk).
target_compile_definitions(crowdwalk_viewer PRIVATE
  CROWDWALK_FIGURE_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/figure/run_figure.py"
  CROWDWALK_INSTALLED_FIGURE_SCRIPT="${CMAKE_INSTALL_DATADIR}/crowdwalk/run_figure.py")
install(FILES ${PROJECT_SOURCE_DIR}/scripts/figure/run_figure.py DESTINATION ${CMAKE_INSTALL_DATADIR}/crowdwalk)
