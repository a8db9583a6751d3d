#' @useDynLib rglvtk, .registration = TRUE
#' @importFrom Rcpp evalCpp
NULL

# Session state that must be released when R exits.
.rglvtk <- new.env(parent = emptyenv())

.onLoad <- function(libname, pkgname) {
  rglvtk_init()
  # Closing devices at exit releases their GL contexts and stops a private
  # Xvfb; if R dies instead, the Xvfb gets SIGTERM from the kernel.
  reg.finalizer(.rglvtk, function(e) try(rglvtk_shutdown(), silent = TRUE), onexit = TRUE)
  # Snapshots written in the background are in place after every top-level
  # call (R/snapshot.R).
  .rglvtk$flush_callback <- addTaskCallback(flush_snapshots_callback, name = "rglvtk.snapshots")
}

.onUnload <- function(libpath) {
  if (!is.null(.rglvtk$flush_callback)) try(removeTaskCallback(.rglvtk$flush_callback), silent = TRUE)
  try(rglvtk_shutdown(), silent = TRUE)
  library.dynam.unload("rglvtk", libpath)
}
