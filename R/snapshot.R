#' Save the current device's picture as a PNG file
#'
#' `rgl.snapshot()` saves the picture and returns once the PNG is complete
#' and in place, as rgl's does: the next line of a script, of a function or
#' of a loop can read it, copy it or hand it to another program.
#'
#' Renders the current device and writes the frame, at the window's size, to
#' `filename`.
#'
#' PNGs are compressed with zlib level 1 by default: on an 800 x 800 render
#' that took 11 ms for a 120 KB file, against 50 ms for 85 KB with libpng's
#' default settings. `rgl.quality(png = 0:9)` sets the level per device;
#' `options(rglvtk.png.compression = 0:9)` overrides it for all devices.
#'
#' @section Writing in the background (opt-in):
#' With `background = TRUE`, the frame is read back at once (later changes to
#' the scene never reach the file) and its PNG is encoded and written by a
#' background thread while R goes on to draw the next frame. The file may
#' then appear a little after `rgl.snapshot()` returns; call `snapshotWait()`
#' before anything reads it. It is complete and in place (under its name,
#' atomically, as described below):
#' \itemize{
#' \item when `snapshotWait()` returns;
#' \item before the next `rgl.snapshot()` or [snapshot3d()] starts writing
#'   (whatever its file name: one frame is written at a time);
#' \item before [rgl.close()], [close3d()], [rgl.quit()] and the closing of the
#'   package or of R return;
#' \item before rglvtk reads a file (a texture, [readOBJ()], [readSTL()],
#'   [readPLY()]);
#' \item before a fork ([parallel::mclapply()]): the children see the file;
#' \item at the end of each top-level call at the R prompt or in an
#'   `Rscript` file.
#' }
#' What can be checked at once is checked by `rgl.snapshot()` itself (a bad
#' name, a missing or unwritable directory, a target that must not be
#' replaced), and device nodes, FIFOs and files with several hard links are
#' written before it returns. A background write that fails later (a full
#' disk, for one) is reported, naming the file, at the next flush point: as
#' an error by `snapshotWait()` and by the next snapshot (which then writes
#' nothing, so a loop stops where a synchronous one would), as a warning at
#' the others. While knitr runs a document (`knitr.in.progress`) every
#' snapshot is written before `rgl.snapshot()` returns, whatever
#' `background` says. [movie3d()] writes its frames this way itself and
#' waits for the last one before it assembles the movie.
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
#' @param background `TRUE` to write the PNG in a background thread while R
#'   goes on (section "Writing in the background"); by default (`FALSE`) the
#'   file is complete when `rgl.snapshot()` returns. An rglvtk extension.
#' @return `rgl.snapshot()`: `filename`, invisibly. `snapshotWait()`:
#'   `TRUE`, invisibly, once no snapshot is being written.
#' @seealso [rgl.open()]
#' @examples
#' rgl.open(width = 120, height = 80, offscreen = TRUE)
#' f <- tempfile(fileext = ".png")
#' rgl.snapshot(f)
#' dim(png::readPNG(f))  # complete when rgl.snapshot() returns
#' # An animation whose PNGs are written while the next frame is drawn.
#' frames <- file.path(tempdir(), sprintf("frame-%02d.png", 1:4))
#' for (k in 1:4) {
#'   rgl.viewpoint(theta = 90 * k)
#'   rgl.snapshot(frames[k], background = TRUE)
#' }
#' snapshotWait()  # all frames are in place
#' all(file.exists(frames))
#' rgl.close()
#' @export
rgl.snapshot <- function(filename, fmt = "png", top = TRUE, format = fmt, background = FALSE) {
  filename <- check_string(filename, "filename")
  check_choice(format, if (missing(format)) "fmt" else "format", "png")
  check_flag(top, "top")
  background <- check_flag(background, "background") &&
    # knitr runs a whole document as one call, and its chunks pass the file
    # on at once (include_graphics()).
    !isTRUE(getOption("knitr.in.progress"))
  level <- getOption("rglvtk.png.compression")
  level <- if (is.null(level)) -1L else check_count(level, "rglvtk.png.compression", 0, 9)
  # Internal, for the tests: the side of the tiles a supersampled snapshot
  # renders its large frame in (NULL: 2048, at most what the GL renders).
  tile <- getOption("rglvtk.snapshot.tile")
  tile <- if (is.null(tile)) 0L else check_count(tile, "rglvtk.snapshot.tile", 16, 16384)
  ensure_device()
  vtk_call(rglvtk_snapshot, path.expand(filename), level, background, tile)
  invisible(filename)
}

#' @rdname rgl.snapshot
#' @export
snapshotWait <- function() {
  vtk_call(rglvtk_snapshot_flush, TRUE)
  invisible(TRUE)
}

# The flush points other than snapshotWait() and the next snapshot: a failed
# background write becomes a warning naming the file.
flush_snapshots <- function() {
  vtk_call(rglvtk_snapshot_flush, FALSE)
  invisible(NULL)
}

# addTaskCallback(): runs after every top-level call at the prompt or in an
# Rscript file. Stays registered (TRUE).
flush_snapshots_callback <- function(expr, value, ok, visible) {
  try(flush_snapshots(), silent = TRUE)
  TRUE
}
