#' Save the current device's picture as a PNG file
#'
#' Renders the current device and writes the frame, at the window's size, to
#' `filename`.
#'
#' PNGs are compressed with zlib level 1 by default: on an 800 x 800 render
#' that took 11 ms for a 120 KB file, against 50 ms for 85 KB with libpng's
#' default settings. `rgl.quality(png = 0:9)` sets the level per device;
#' `options(rglvtk.png.compression = 0:9)` overrides it for all devices.
#'
#' @section The file written:
#' A snapshot never damages the file it writes, and a failed one (an
#' unwritable directory, a full disk, the R process killed) leaves nothing
#' behind. A symbolic link is followed and the file it names is written, as
#' R's own [grDevices::png()] does. Then, by what `filename` is:
#' \itemize{
#' \item a new file, or an existing regular file: the PNG is written into an
#'   unnamed temporary file in the same directory (Linux's `O_TMPFILE`) and
#'   linked into place, or renamed over the old file, only when complete, so
#'   readers see the old picture or the new one. A replaced file keeps its
#'   permissions and, where possible (always as root), its owner. On a file
#'   system without `O_TMPFILE` (NFS, for one) the temporary file is named
#'   `.rglvtk-<pid>-XXXXXX` -- short, so that any legal file name works --,
#'   and the next snapshot in that directory removes such files left by
#'   processes that died while writing them (once nobody has written them for
#'   a minute).
#' \item a file with several hard links, or one whose owner could not be kept:
#'   written in place, as `png()` writes, so that every name shows the new
#'   picture. The PNG is composed first, so only a failure while copying it
#'   in (a full disk) can leave such a file partial.
#' \item a character device (`/dev/null`) or a FIFO: the PNG is written into it
#'   and it stays what it is. A FIFO that no process reads is an error at
#'   once, a reader that stops reading one after 10 seconds.
#' \item a directory, a socket or a block device: an error.
#' }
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
