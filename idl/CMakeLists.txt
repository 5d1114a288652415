# IDL types are generated at build time with fastddsgen into the build tree; nothing
# generated is committed. One fastddsgen run handles all files, so an included file
# (Common.idl) is never written by two commands at once.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(idl_names Common TeleopCommand RobotState LinkStats ForceFeedback OperatorControl HmiState)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen/satyrr_msgs)
set(idl_files)
set(gen_sources)
foreach(stem IN LISTS idl_names)
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/${stem}.idl)
  list(APPEND gen_sources ${gen_dir}/${stem}.h ${gen_dir}/${stem}.cxx
                          ${gen_dir}/${stem}PubSubTypes.h ${gen_dir}/${stem}PubSubTypes.cxx)
endforeach()

add_custom_command(
  OUTPUT ${gen_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${FASTDDSGEN} -replace -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${gen_dir} ${idl_files}
  DEPENDS ${idl_files}
  COMMENT "fastddsgen: generating DDS types"
  VERBATIM)

add_library(satyrr_idl STATIC ${gen_sources})
target_include_directories(satyrr_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/gen)
target_link_libraries(satyrr_idl PUBLIC fastrtps fastcdr)
set_target_properties(satyrr_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(satyrr::idl ALIAS satyrr_idl)
