# knitr: chunks that draw with rglvtk get their picture in the document, a
# live viewer in HTML output and a PNG snapshot elsewhere (PDF, Word).

#' Put rglvtk scenes into knitr documents
#'
#' Call `setupKnitr()` once, early in an R Markdown or Quarto document. From
#' then on every chunk that changes the current rglvtk scene (adds or removes
#' shapes, lights, the bbox, changes the viewpoint or the background) gets
#' the scene after its code: in HTML output as an interactive
#' [rglvtkWidget()], in every other output (PDF, Word, Markdown) as a PNG
#' snapshot of the device, placed as knitr places plots (`fig.cap`,
#' `out.width`, `fig.align` apply). Chunks that draw nothing get nothing. No
#' explicit snapshot or widget call is needed.
#'
#' `hook_rglvtk()` is the chunk hook that does it (knitr calls it through
#' the chunk option `rglvtk`, which `setupKnitr()` turns on for every chunk;
#' `rglvtk = FALSE` turns it off for one). `hook_rgl()` and `hook_webgl()`
#' are rgl's hooks: the PNG, or the widget, whatever the output.
#'
#' @param autoprint rgl's switch for printing low-level changes as base
#'   graphics do. rglvtk always shows a chunk's changes; `TRUE` also opens a
#'   new device for each chunk and closes it afterwards (the defaults of the
#'   two options below).
#' @param rgl.newwindow,rgl.closewindows The default chunk options: open a
#'   new device before each chunk, close the devices the chunk leaves open.
#' @param before,options,envir knitr's chunk hook arguments.
#' @return `setupKnitr()`: nothing useful, invisibly. The hooks: the text
#'   knitr puts into the document.
#' @seealso [rglvtkWidget()], [snapshot3d()]
#' @examples
#' rmd <- tempfile(fileext = ".Rmd")
#' writeLines(c("```{r, include = FALSE}", "library(rglvtk)", "setupKnitr()", "```",
#'              "```{r}", "open3d(windowRect = c(0, 0, 200, 200))",
#'              "spheres3d(0, 0, 0, radius = 1, color = 'red')", "```"), rmd)
#' owd <- setwd(tempdir())  # knitr writes the figure/ directory here
#' md <- knitr::knit(rmd, output = "scene.md", quiet = TRUE)
#' grep("png", readLines(md), value = TRUE)  # the snapshot, in Markdown
#' setwd(owd)
#' close3d()
#' @export
setupKnitr <- function(autoprint = FALSE, rgl.newwindow = autoprint,
                       rgl.closewindows = autoprint) {
  if (!requireNamespace("knitr", quietly = TRUE)) stop("setupKnitr() needs knitr", call. = FALSE)
  check_flag(autoprint, "autoprint")
  check_flag(rgl.newwindow, "rgl.newwindow")
  check_flag(rgl.closewindows, "rgl.closewindows")
  knitr::knit_hooks$set(rglvtk = hook_rglvtk)
  knitr::opts_chunk$set(rglvtk = TRUE, rgl.newwindow = rgl.newwindow,
                        rgl.closewindows = rgl.closewindows)
  invisible(NULL)
}

# What a chunk may change: the current device and the ids of everything in
# its scene (a new viewpoint, background or bbox gets a new id).
scene_signature <- function() {
  dev <- rglvtk_device_cur()
  if (dev == 0L) return(list(dev = 0L))
  list(dev = dev, ids = ids3d("all", subscene = 0))
}

chunk_state <- new.env(parent = emptyenv())

#' @rdname setupKnitr
#' @export
hook_rglvtk <- function(before, options, envir) {
  # knitr runs a hook whose option is not NULL, FALSE included.
  if (isFALSE(options$rglvtk)) return(invisible(NULL))
  if (before) {
    chunk_state$devices <- rglvtk_device_ids()
    if (isTRUE(options$rgl.newwindow)) {
      size <- knitr_pixels(options)
      open3d(windowRect = c(0, 0, size))
    }
    chunk_state$signature <- scene_signature()
    return(invisible(NULL))
  }
  changed <- !identical(scene_signature(), chunk_state$signature)
  out <- if (changed && rglvtk_device_cur() != 0L) {
    if (knitr::is_html_output()) hook_webgl(FALSE, options, envir) else hook_rgl(FALSE, options, envir)
  }
  if (isTRUE(options$rgl.closewindows)) {
    for (dev in setdiff(rglvtk_device_ids(), chunk_state$devices)) close3d(dev)
  }
  out
}

#' @rdname setupKnitr
#' @export
hook_rgl <- function(before, options, envir) {
  if (before || rglvtk_device_cur() == 0L) return(invisible(NULL))
  options <- utils::modifyList(knitr::opts_chunk$get(), options)
  options$fig.ext <- "png"
  options$fig.num <- 1L
  file <- knitr::fig_path("png", options, 1L)
  dir.create(dirname(file), recursive = TRUE, showWarnings = FALSE)
  rgl.snapshot(file)
  knitr::hook_plot_custom(FALSE, options, envir)
}

#' @rdname setupKnitr
#' @export
hook_webgl <- function(before, options, envir) {
  if (before || rglvtk_device_cur() == 0L) return(invisible(NULL))
  size <- knitr_pixels(options)
  out <- knitr::knit_print(rglvtkWidget(width = size[1], height = size[2]), options = options)
  knitr::knit_meta_add(attr(out, "knit_meta"))
  paste0("\n\n", as.character(out), "\n\n")
}

# A chunk's figure size in pixels (fig.width and fig.height are inches).
knitr_pixels <- function(options) {
  dpi <- if (is.numeric(options$dpi)) options$dpi else 72
  w <- if (is.numeric(options$fig.width)) options$fig.width[1] else 7
  h <- if (is.numeric(options$fig.height)) options$fig.height[1] else 7
  as.integer(round(c(w, h) * dpi))
}
