# solvers: the domain-free nonlinear program (Nlp), its Ipopt and NLopt back ends and multistart.
# Only these files include the solvers' headers.
hexapod_layer(
  solvers
  SOURCES ipopt_backend.cpp nlopt_backend.cpp solve.cpp
  PUBLIC hexapod::core Threads::Threads
  PRIVATE PkgConfig::IPOPT NLopt::nlopt)
