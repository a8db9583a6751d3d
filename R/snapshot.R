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
#' @param fmt File format, classic RGL's name for it; only `"png"` is
#'   supported (vector formats: [rgl.postscript()]).
#' @param top Classic RGL's flag for raising the window first; rglvtk reads
#'   the frame without raising anything, so it only needs to be `TRUE` or
#'   `FALSE`.
#' @param format The thesis's name for `fmt`.
#' @return `filename`, invisibly.
#' @seealso [rgl.open()]
#' @examples
#' rgl.open(width = 120, height = 80, offscreen = TRUE)
#' f <- tempfile(fileext = ".png")
#' rgl.snapshot(f)
#' file.info(f)$size > 0
#' rgl.close()
#' @export
rgl.snapshot <- function(filename, fmt = "png", top = TRUE, format = fmt) {
  filename <- check_string(filename, "filename")
  check_choice(format, if (missing(format)) "fmt" else "format", "png")
  check_flag(top, "top")
  level <- getOption("rglvtk.png.compression")
  level <- if (is.null(level)) -1L else check_count(level, "rglvtk.png.compression", 0, 9)
  ensure_device()
  vtk_call(rglvtk_snapshot, path.expand(filename), level)
  invisible(filename)
}
