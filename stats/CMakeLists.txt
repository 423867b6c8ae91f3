# elaston_stats: statistics of contact ("elaston") energies and forces. Plain C++20 with GSL and Eigen;
# no Qt, VTK or HDF5 (layering: engine <- stats <- app <- widgets).
add_library(elaston_stats STATIC
  src/gsl_init.cpp
  src/validate.cpp
  src/special.cpp
  src/gauss_legendre.cpp
  src/polylog.cpp
  src/bose_einstein.cpp
  src/energy_laws.cpp
  src/fitted_law.cpp
  src/rng.cpp
  src/sampling.cpp
  src/model.cpp
  src/be_likelihood.cpp
  src/ml_be.cpp
  src/ml_simple.cpp
  src/histogram.cpp
  src/nlls.cpp
  src/histogram_fit.cpp
  src/model_comparison.cpp
  src/bootstrap.cpp
  src/tail_fit.cpp
  src/regression.cpp
  src/ensemble.cpp
  src/radjai_law.cpp
  src/force_laws.cpp
  src/force_law_sampling.cpp
  src/force_fit_simple.cpp
  src/mueth_fit.cpp
  src/force_law_comparison.cpp
  src/format.cpp
)
target_include_directories(elaston_stats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(elaston_stats PUBLIC cxx_std_20)
target_link_libraries(elaston_stats PUBLIC GSL::gsl GSL::gslcblas Eigen3::Eigen elaston_text
                                    PRIVATE elaston_warnings elaston_fastmath)
