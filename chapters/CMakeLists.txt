# One folder per chapter, in syllabus order; each adds a library (its solver and CPU twin)
# that later chapters link, and a program ch<NN>_<name>.
file(GLOB chapter_dirs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*)
list(SORT chapter_dirs)
foreach(dir IN LISTS chapter_dirs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# What each chapter adds, as its build declares it, for the box "what this chapter adds" at the
# top of its book page: build/chapters/NN_name/adds.txt, one `key value...` line per list, paths
# relative to chapters/NN_name/ (shaders: to shaders/NN_name/). book/build.sh adds the program's
# own --list-params and --describe, and book/filters/book.lua subtracts what the chapters in
# `builds_on` (the chapter libraries chNN links) already had. The folders are globbed again at
# every build (CONFIGURE_DEPENDS), so a new shader or scene is in the box without a reconfigure.
# "TARGET its sources...", relative to `base`, or nothing when there is no such target.
function(sf_chapter_sources_of target base out)
  set(files "")
  if(TARGET ${target})
    set(files ${target})
    get_target_property(sources ${target} SOURCES)
    foreach(source IN LISTS sources)
      get_filename_component(source ${source} ABSOLUTE BASE_DIR ${base})
      file(RELATIVE_PATH source ${base} ${source})
      list(APPEND files ${source})
    endforeach()
  endif()
  list(JOIN files " " files)
  set(${out} "${files}" PARENT_SCOPE)
endfunction()

foreach(dir IN LISTS chapter_dirs)
  string(SUBSTRING ${dir} 0 2 nn)
  if(NOT TARGET ch${nn})
    continue()
  endif()
  set(here ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
  set(builds_on "")
  get_target_property(links ch${nn} LINK_LIBRARIES)
  foreach(link IN LISTS links)
    if(link MATCHES "^ch([0-9][0-9])$")
      list(APPEND builds_on ${CMAKE_MATCH_1})
    endif()
  endforeach()
  list(JOIN builds_on " " builds_on)
  sf_chapter_sources_of(ch${nn} ${here} library)
  sf_chapter_sources_of(ch${dir} ${here} program)
  sf_chapter_sources_of(bench${dir} ${here} benchmark)
  file(GLOB headers CONFIGURE_DEPENDS RELATIVE ${here} ${here}/*.h)
  file(GLOB scenes CONFIGURE_DEPENDS RELATIVE ${here} ${here}/scenes/*)
  file(GLOB shaders CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/shaders/${dir} ${PROJECT_SOURCE_DIR}/shaders/${dir}/*)
  foreach(list headers scenes shaders)
    list(SORT ${list})
    list(JOIN ${list} " " ${list})
  endforeach()
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${dir}/adds.txt CONTENT
"chapter ${dir}
builds_on ${builds_on}
library ${library}
program ${program}
benchmark ${benchmark}
headers ${headers}
shaders ${shaders}
scenes ${scenes}
")
endforeach()
