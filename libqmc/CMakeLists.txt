# libqmc: low-discrepancy sequences, randomisations, pseudo-random baselines, discrepancy.
# Knows nothing else of qmcrad. Boost is used privately, for the Joe-Kuo Sobol table.
qmcrad_library(qmc
  SOURCES
    src/radical_inverse.cpp
    src/generators.cpp
    src/scramble.cpp
    src/sequence.cpp
    src/radical_inverse_source.cpp
    src/sobol_source.cpp
    src/stream_source.cpp
    src/discrepancy.cpp
  PRIVATE_LINKS Boost::headers)
