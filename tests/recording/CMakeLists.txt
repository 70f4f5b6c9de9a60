tecs_add_test(crc32_test crc32_test.cpp LIBS tecs::recording)
tecs_add_test(mcap_roundtrip_test mcap_roundtrip_test.cpp LIBS tecs::recording LABELS threads)
tecs_add_test(mcap_structure_test mcap_structure_test.cpp LIBS tecs::recording zstd lz4)
tecs_add_test(mcap_damage_test mcap_damage_test.cpp LIBS tecs::recording)
tecs_add_test(mcap_foreign_test mcap_foreign_test.cpp LIBS tecs::recording)
# The parsers' allocation bounds on hostile input (operator new replaced in this binary).
tecs_add_test(allocation_bound_test allocation_bound_test.cpp LIBS tecs::recording tecs::cdr tecs::core zstd)
