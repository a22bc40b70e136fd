# The `walters` command (run / check / help on TOML case files) and the case-file library it
# shares with the validation programs (which read the shipped cases of validation/cases/).
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)

set(WALTERS_CASES_DIR "${PROJECT_SOURCE_DIR}/validation/cases")
add_library(walters_case STATIC case.cpp study.cpp planform_study.cpp towed_study.cpp)
target_include_directories(walters_case PUBLIC .)
target_link_libraries(walters_case PUBLIC walters walters_audit_support tomlplusplus::tomlplusplus)
target_compile_definitions(walters_case PUBLIC WALTERS_CASES_DIR="${WALTERS_CASES_DIR}")
walters_set_warnings(walters_case)

add_executable(walters_cli main.cpp)
target_link_libraries(walters_cli PRIVATE walters_case CLI11::CLI11)
set_target_properties(walters_cli PROPERTIES OUTPUT_NAME walters RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
walters_set_warnings(walters_cli)
install(TARGETS walters_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The key reference of the docs, generated from the schemas.
add_custom_command(OUTPUT "${PROJECT_BINARY_DIR}/docs/generated/case-files.md"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${PROJECT_BINARY_DIR}/docs/generated"
  COMMAND walters_cli help --markdown-page "${PROJECT_BINARY_DIR}/docs/generated/case-files.md"
  DEPENDS walters_cli VERBATIM)
add_custom_target(walters_case_reference DEPENDS "${PROJECT_BINARY_DIR}/docs/generated/case-files.md")
