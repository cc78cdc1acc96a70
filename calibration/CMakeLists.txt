# pcrit_calibration: Young–Laplace baseline, ΔP_c models, fits, design. Depends on solver only.
file(GLOB_RECURSE PCRIT_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The default surrogate table, compiled in (default_table.hpp); a change to the CSV reconfigures.
set(PCRIT_DEFAULT_TABLE_REL data/surrogate/static_d02.csv)
set(PCRIT_DEFAULT_TABLE ${PROJECT_SOURCE_DIR}/${PCRIT_DEFAULT_TABLE_REL})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PCRIT_DEFAULT_TABLE})
file(READ ${PCRIT_DEFAULT_TABLE} PCRIT_DEFAULT_TABLE_TEXT)
configure_file(default_table_text.cpp.in ${CMAKE_BINARY_DIR}/generated/default_table_text.cpp @ONLY)
list(APPEND PCRIT_CALIBRATION_SOURCES ${CMAKE_BINARY_DIR}/generated/default_table_text.cpp)
add_library(pcrit_calibration STATIC ${PCRIT_CALIBRATION_SOURCES})
target_link_libraries(pcrit_calibration PUBLIC pcrit_solver Ceres::ceres NLopt::nlopt GSL::gsl)
