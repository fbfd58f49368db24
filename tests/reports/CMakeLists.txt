# tests/reports: the SVG plotting module, the Results serialisation and the renderers.
blue_add_test(NAME test_reports
  SOURCES svg_plot.test.cpp render.test.cpp review.test.cpp diff.test.cpp
  LIBS blue::reports)
