# Plots on PNG/SVG files with cairo: field quivers, tracks, areas.
vfleet_library(vfleet_plot SOURCES canvas.cpp colormap.cpp DEPS Eigen3::Eigen)
target_link_libraries(vfleet_plot PRIVATE PkgConfig::CAIRO)
