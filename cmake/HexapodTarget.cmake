# What every target of the project gets, per target rather than globally (so that a project that
# adds hexapod as a subproject keeps its own flags): C++20, the warnings, the unity build and,
# when asked, the sanitizers and the fuzzer's coverage instrumentation.
function(hexapod_target_options target)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_compile_features(${target} INTERFACE cxx_std_20)
    return()
  endif()
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ${HEXAPOD_UNITY_BUILD}
                                             UNITY_BUILD_BATCH_SIZE 0)
  if(HEXAPOD_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined
                                             -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(HEXAPOD_BUILD_FUZZERS)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# One layer of src/hexapod: the target hexapod_<layer> (ALIAS hexapod::<layer>) of the given
# sources, whose headers are included as "hexapod/<layer>/name.hpp". Each layer has an include
# root of its own in the build tree (include/<layer>/hexapod/<layer>, a link to the sources), so
# a target sees the headers of its own layer and of the layers it links, and no others: an
# include of a layer above, or of a sibling, does not compile.
#   hexapod_layer(<layer> [SOURCES files...] [PUBLIC targets...] [PRIVATE targets...])
function(hexapod_layer layer)
  cmake_parse_arguments(arg "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(root ${PROJECT_BINARY_DIR}/include/${layer})
  file(MAKE_DIRECTORY ${root}/hexapod)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/hexapod/${layer} SYMBOLIC)
  set(target hexapod_${layer})
  if(arg_SOURCES)
    add_library(${target} STATIC ${arg_SOURCES})
    set(scope PUBLIC)
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(hexapod::${layer} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer})
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${root}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} ${scope} ${arg_PUBLIC})
  if(arg_PRIVATE)
    target_link_libraries(${target} PRIVATE ${arg_PRIVATE})
  endif()
  hexapod_target_options(${target})
  set_property(GLOBAL APPEND PROPERTY HEXAPOD_LAYERS ${layer})
endfunction()
