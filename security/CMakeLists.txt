# security/ — DDS Security for TECS (docs/dds.md, Security), with OpenSSL from Debian.
# tecs::credentials: a node's files in a keystore, checked before it joins (every node links it).
# tecs::keystore: making the keystore, its CAs, governance and per-node permissions (tecs only).
find_package(OpenSSL 3 REQUIRED)

add_library(tecs_credentials
  src/openssl.cpp
  src/smime.cpp
  src/permission_grants.cpp
  src/credentials.cpp
)
add_library(tecs::credentials ALIAS tecs_credentials)
target_include_directories(tecs_credentials PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           ${PROJECT_SOURCE_DIR}/idl/include)
target_link_libraries(tecs_credentials PUBLIC OpenSSL::Crypto)

add_library(tecs_keystore src/keystore.cpp)
add_library(tecs::keystore ALIAS tecs_keystore)
target_link_libraries(tecs_keystore PUBLIC tecs::credentials tecs::dds)
