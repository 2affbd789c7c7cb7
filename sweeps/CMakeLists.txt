# braver_sweeps: sweeps of `braver run` processes (points, manifest, results, backends). It runs
# the braver executable and reads its files; it links no simulation code.
braver_library(braver_sweeps yaml-cpp)
