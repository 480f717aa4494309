# hal_figures: the measures' pictures (issue 6): the CVI graph (the paper's
# Fig. 4), external vs internal (Fig. 5), atoms as bars (Figs. 9-10); and
# tracks over time with their atoms (hal plot, issue 13).
add_library(hal_figures
  atom_bars.cpp
  cvi_graph.cpp
  track_plot.cpp
  views_chart.cpp)
target_link_libraries(hal_figures PUBLIC hal_plot hal_measures hal_grammar fmt::fmt)
