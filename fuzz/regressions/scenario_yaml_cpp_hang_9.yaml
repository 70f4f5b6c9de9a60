# wTRa
[ls i aneuvs": the syste@,,],,,,,,,,,þÿìt¡r