# The layers of src/hexapod, each a target that links only the layers below it
# (docs/architecture.md): core -> analysis -> solvers -> design | calibration -> io -> cli.
add_subdirectory(hexapod/core)
add_subdirectory(hexapod/analysis)
add_subdirectory(hexapod/solvers)
add_subdirectory(hexapod/design)
add_subdirectory(hexapod/calibration)
add_subdirectory(hexapod/io)
add_subdirectory(hexapod/cli)
