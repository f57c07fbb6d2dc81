# crowdwalk_add_module(NAME SOURCES ... DEPENDS ...): one library per module, alias crowdwalk::NAME.
set(CROWDWALK_EXPORTED_TARGETS "" CACHE INTERNAL "")
function(crowdwalk_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(crowdwalk_${name} ${ARG_SOURCES})
  add_library(crowdwalk::${name} ALIAS crowdwalk_${name})
  set_target_properties(crowdwalk_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME crowdwalk_${name}
                        POSITION_INDEPENDENT_CODE ON)
  target_include_directories(crowdwalk_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(crowdwalk_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS}
                        $<BUILD_INTERFACE:crowdwalk_warnings>)
  set(CROWDWALK_EXPORTED_TARGETS ${CROWDWALK_EXPORTED_TARGETS} crowdwalk_${name} CACHE INTERNAL "")
endfunction()
