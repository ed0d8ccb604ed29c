# One folder per chapter, in syllabus order; each adds a library (its solver and CPU twin)
# that later chapters link, and a program ch<NN>_<name>.
file(GLOB chapter_dirs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*)
list(SORT chapter_dirs)
foreach(dir IN LISTS chapter_dirs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
