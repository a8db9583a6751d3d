# Calls a C++ entry point and raises the messages VTK and Xlib queued during
# it as R warnings -- after the C++ code has returned, also when it failed.
vtk_call <- function(f, ...) {
  on.exit(raise_vtk_messages())
  f(...)
}

raise_vtk_messages <- function() {
  for (m in rglvtk_messages()) warning(m, call. = FALSE)
}
