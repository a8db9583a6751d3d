#' Ids of drawn objects, and small helpers that rgl 1.x scripts call
#'
#' rgl 1.x marks the ids its functions return: `lowlevel()` for those of a
#' primitive (`points3d()`), `highlevel()` for those of a whole plot
#' (`plot3d()`). In R Markdown, rgl prints a highlevel id as its widget; at
#' the console both print nothing, and so it is here: they are the ids with
#' a class, so that scripts that call `highlevel()` to "trigger the display"
#' run unchanged.
#'
#' `rgl.dev.list()` lists the open devices (named `"vtk"`, where rgl says
#' `"glX"` or `"null"`), in the order of their ids. `rgl.useNULL()` says
#' whether `options(rgl.useNULL = TRUE)` (or the environment variable
#' `RGL_USE_NULL`) asks for devices without a window; rglvtk then opens
#' offscreen devices. `in_pkgdown_example()` is `TRUE` only while pkgdown
#' builds examples.
#'
#' @param ids Object ids.
#' @param x An object of class `"rglId"`.
#' @param ... Ignored.
#' @return `lowlevel()`, `highlevel()`: `ids` with class `c("rglLowlevel" or
#'   "rglHighlevel", "rglId", "numeric")`. `rgl.dev.list()`: a named integer
#'   vector. The others: `TRUE` or `FALSE`.
#' @examples
#' open3d(windowRect = c(0, 0, 128, 128))
#' id <- highlevel(points3d(1:3, 1:3, 1:3))
#' class(id)
#' id          # prints nothing
#' unclass(id)
#' rgl.dev.list()
#' close3d()
#' @export
lowlevel <- function(ids = integer()) {
  structure(ids, class = c("rglLowlevel", "rglId", "numeric"))
}

#' @rdname lowlevel
#' @export
highlevel <- function(ids = integer()) {
  structure(ids, class = c("rglHighlevel", "rglId", "numeric"))
}

#' @rdname lowlevel
#' @export
print.rglId <- function(x, ...) invisible(x)

#' @rdname lowlevel
#' @export
rgl.dev.list <- function() {
  ids <- sort(rglvtk_device_ids())
  stats::setNames(as.integer(ids), rep("vtk", length(ids)))
}

#' @rdname lowlevel
#' @export
rgl.useNULL <- function() {
  value <- getOption("rgl.useNULL", Sys.getenv("RGL_USE_NULL"))
  isTRUE(as.logical(value))
}

#' @rdname lowlevel
#' @export
in_pkgdown_example <- function() {
  nzchar(Sys.getenv("IN_PKGDOWN"))
}
