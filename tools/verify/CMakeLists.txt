# Verification arithmetic (Simpson impulse, low-pass filter, L2, GCI, cost
# law), exact solutions (Riemann, Noh, Sedov, slab impact) and the `gci`,
# `filter`, `converge` and `compare` subcommands that use them.
# The arithmetic files do no I/O; history_csv, summary_json,
# convergence_report and the *_command files do.
find_package(nlohmann_json REQUIRED)

add_library(foisph_verify
  simpson.cpp
  resample.cpp
  filter.cpp
  l2.cpp
  gci.cpp
  cost_law.cpp
  convergence.cpp
  history_csv.cpp
  summary_json.cpp
  convergence_report.cpp
  gci_command.cpp
  filter_command.cpp
  converge_command.cpp
  run_process.cpp
  flow_state.cpp
  exact_riemann.cpp
  exact_noh.cpp
  exact_sedov.cpp
  exact_slab.cpp
  profile_bins.cpp
  compare_command.cpp
)
target_include_directories(foisph_verify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foisph_verify
  PUBLIC foisph_command_line GSL::gsl PkgConfig::FFTW3 foisph_run_summary
  PRIVATE foisph_particles_h5 nlohmann_json::nlohmann_json)
# converge runs the plot script from the source tree, with the system
# interpreter first (Debian's matplotlib belongs to it).
find_program(FOISPH_PYTHON_EXE NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FOISPH_PYTHON_EXE)
  find_program(FOISPH_PYTHON_EXE NAMES python3)
endif()
if(NOT FOISPH_PYTHON_EXE)
  set(FOISPH_PYTHON_EXE python3)
endif()
target_compile_definitions(foisph_verify PRIVATE
  FOISPH_PLOT_CONVERGENCE_SCRIPT="${PROJECT_SOURCE_DIR}/tools/plot_convergence.py"
  FOISPH_PLOT_COMPARE_SCRIPT="${PROJECT_SOURCE_DIR}/tools/plot_compare.py"
  FOISPH_VERIFY_PYTHON="${FOISPH_PYTHON_EXE}")
