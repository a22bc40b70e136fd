# Derivation checks: every derivations/checks/check_<name>.cpp verifies numerically a step of
# a derivation page (derivations/*.md), e.g. a closed-form integral against quadrature. All of
# them make one Boost.Test program, derivation_checks; ctest runs each file's suite
# check_<name> as derivation.<name> (label `derivation`).

file(GLOB WALTERS_DERIVATION_CHECKS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/checks/check_*.cpp")
walters_add_boost_test_program(derivation_checks derivation derivation ${WALTERS_DERIVATION_CHECKS})

walters_single_threaded_blas_tests()
