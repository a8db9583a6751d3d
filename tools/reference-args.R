# What tools/classic-references.R and tools/3d-references.R share: their
# command line (--only=a,b and --out=DIR) and what they need to run (rgl
# under xvfb-run). Sourced from the top of the checkout.

args <- commandArgs(trailingOnly = TRUE)
arg_value <- function(name, default = NULL) {
  hit <- grep(sprintf("^--%s=", name), args, value = TRUE)
  if (length(hit) == 0) default else sub(sprintf("^--%s=", name), "", hit[length(hit)])
}
only <- arg_value("only")
only <- if (is.null(only)) NULL else strsplit(only, ",")[[1]]

require_reference_tools <- function() {
  if (!nzchar(Sys.which("xvfb-run"))) stop("xvfb-run is needed (Debian: xvfb)")
  if (!nzchar(system.file(package = "rgl"))) stop("rgl is not installed")
}
