# idl/ — the TECS topics in OMG IDL (idlc -> C types) and tecs::dds, the one thin C++ layer
# over the Cyclone DDS C API that every app uses. Nothing else calls dds_* directly.
find_package(CycloneDDS REQUIRED)

idlc_generate(TARGET tecs_idl_types FILES tecs.idl WARNINGS no-implicit-extensibility)
# Every target linking the types compiles idlc's C source; a target with a precompiled header
# (C++) compiles it without one.
function(tecs_idl_source_without_pch target)
  set_source_files_properties(${PROJECT_BINARY_DIR}/idl/tecs.c TARGET_DIRECTORY ${target} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endfunction()

# The loopback configuration is built into the binaries from the shipped file (a change to it,
# or to tecs.idl, re-runs the configuration).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS cyclonedds-loopback.xml tecs.idl)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds-loopback.xml TECS_LOOPBACK_XML)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/loopback_config.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/loopback_config.hpp @ONLY)

file(READ ${CMAKE_CURRENT_SOURCE_DIR}/tecs.idl TECS_IDL_TEXT)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/idl_text.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/idl_text.hpp @ONLY)

add_library(tecs_dds
  src/qos.cpp
  src/domain.cpp
  src/endpoints.cpp
  src/data_listener.cpp
  src/codec.cpp
  src/authority_codec.cpp
  src/topic_registry.cpp
  src/raw_endpoints.cpp
  src/network_config.cpp
  src/contract.cpp
)
add_library(tecs::dds ALIAS tecs_dds)
target_include_directories(tecs_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(tecs_dds PUBLIC tecs_idl_types CycloneDDS::ddsc tecs::core tecs::exec)

# tecs::cdr — the IDL text's types and an XCDR1 decoder by them, for tools that read samples
# by the schema a recording stores (tecs export, tecs verify). No DDS.
add_library(tecs_cdr
  src/cdr/idl_schema.cpp
  src/cdr/cdr_decoder.cpp
)
add_library(tecs::cdr ALIAS tecs_cdr)
target_include_directories(tecs_cdr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
