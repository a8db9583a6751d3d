#' Save the current device's picture as a PNG file
#'
#' Renders the current device and writes the frame, at the window's size, to
#' `filename`. The file is written under a temporary name in the same
#' directory and renamed when complete, so a failed snapshot (an unwritable
#' directory, a full disk) leaves no partial file behind.
#'
#' PNGs are compressed with zlib level 1 by default: on an 800 x 800 render
#' that took 11 ms for a 120 KB file, against 50 ms for 85 KB with libpng's
#' default settings. `rgl.quality(png = 0:9)` sets the level per device;
#' `options(rglvtk.png.compression = 0:9)` overrides it for all devices.
#'
#' @param filename Path of the PNG file to write (`~` is expanded).
#' @param format File format; only `"png"` is supported.
#' @return `filename`, invisibly.
#' @seealso [rgl.open()]
#' @examples
#' rgl.open(width = 120, height = 80, offscreen = TRUE)
#' f <- tempfile(fileext = ".png")
#' rgl.snapshot(f)
#' file.info(f)$size > 0
#' rgl.close()
#' @export
rgl.snapshot <- function(filename, format = "png") {
  filename <- check_string(filename, "filename")
  format <- check_choice(format, "format", "png")
  level <- getOption("rglvtk.png.compression")
  level <- if (is.null(level)) -1L else check_count(level, "rglvtk.png.compression", 0, 9)
  ensure_device()
  vtk_call(rglvtk_snapshot, path.expand(filename), level)
  invisible(filename)
}
