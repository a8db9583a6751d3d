# Animation: functions of time that return par3d() settings (par3dinterp(),
# spin3d()), and the loops that play them live (play3d()) or into a movie
# (movie3d()).

#' Interpolator for par3d parameters
#'
#' rgl's `par3dinterp()`: returns a function of time that interpolates
#' `par3d()` values given at key times, for [play3d()] and [movie3d()].
#' User matrices are interpolated as their translation, their perspective
#' row and the unit quaternion of their rotation (each key's quaternion
#' taken with the sign nearer the previous one, so that the path turns the
#' short way), then normalised; `scale` and `zoom` on a log scale; `FOV` as
#' given. `method = "spline"` uses [stats::splinefun()] (periodic when the
#' values cycle, natural otherwise), `"linear"` [stats::approxfun()].
#'
#' Outside the key times the function repeats the sequence forward and
#' backward (`"oscillate"`), forward (`"cycle"`: the first and last values
#' should then be equal, or the last is replaced by the first), holds the
#' end values (`"constant"`), or continues the spline linearly
#' (`"natural"`, spline only).
#'
#' @param times Times of the key values, or a list holding all the other
#'   arguments (and optionally `times`), as `tkpar3dsave()` gives. By
#'   default `0, 1, 2, ...`.
#' @param userMatrix Values of `par3d("userMatrix")`: a list of 4 x 4
#'   matrices, a `4 x 4 x n` array or a `4 x 4n` matrix.
#' @param scale Values of `par3d("scale")`: a list, or an `n x 3` matrix.
#' @param zoom,FOV Values of `par3d("zoom")`, `par3d("FOV")`: lists or
#'   vectors of length n.
#' @param method `"spline"` or `"linear"`.
#' @param extrapolate `"oscillate"`, `"cycle"`, `"constant"` or `"natural"`.
#' @param dev The device the settings are for.
#' @param subscene The subscenes they are for: by default the current
#'   subscene and those that share its mouse actions (rgl's
#'   `par3d("listeners")`).
#' @return A function of one argument, a time, that returns a list of
#'   `dev`, `subscene` and the interpolated values of those of `userMatrix`,
#'   `scale`, `zoom` and `FOV` that were given.
#' @seealso [play3d()], [movie3d()], [spin3d()].
#' @examples
#' f <- par3dinterp(zoom = c(1, 2, 3, 1))
#' f(0)
#' f(1)
#' f(0.5)
#' if (interactive()) play3d(f)
#' close3d()
#' @export
par3dinterp <- function(times = NULL, userMatrix, scale, zoom, FOV,
                        method = c("spline", "linear"),
                        extrapolate = c("oscillate", "cycle", "constant", "natural"),
                        dev = cur3d(), subscene = par3d_listeners(dev)) {
  # As par3d() would: with no device, open one first, so that `dev` names it.
  if (rglvtk_device_cur() == 0L) open3d()
  method <- check_choice(method[1], "method", c("spline", "linear"))
  extrapolate <- check_choice(extrapolate[1], "extrapolate",
                              c("oscillate", "cycle", "constant", "natural"))
  if (extrapolate == "natural" && method != "spline") {
    stop("'extrapolate' = \"natural\" needs method = \"spline\"", call. = FALSE)
  }
  values <- list()
  if (is.list(times)) {
    known <- c("times", "userMatrix", "scale", "zoom", "FOV")
    bad <- setdiff(names(times), known)
    if (length(bad)) stop_arg("times", sprintf("is a list with an unknown entry \"%s\"", bad[1]))
    values <- times[setdiff(names(times), "times")]
    times <- times$times
  }
  if (!missing(userMatrix)) values$userMatrix <- userMatrix
  if (!missing(scale)) values$scale <- scale
  if (!missing(zoom)) values$zoom <- zoom
  if (!missing(FOV)) values$FOV <- FOV
  if (!length(values)) stop("par3dinterp() needs values of userMatrix, scale, zoom or FOV", call. = FALSE)
  keys <- interp_keys(values)
  n <- nrow(keys$data)
  if (is.null(times)) times <- seq_len(n) - 1
  if (!is.numeric(times) || length(times) != n || anyNA(times) || any(!is.finite(times))) {
    stop_arg("times", sprintf("must be %d finite numbers, one per key value", n))
  }
  if (n > 1 && any(diff(times) <= 0)) stop_arg("times", "must increase")
  force(dev)
  force(subscene)
  data <- keys$data
  if (extrapolate == "oscillate" && n > 1) {
    # Forward, then backward: one cycle of twice the length.
    times <- c(times, 2 * times[n] - rev(times)[-1])
    data <- rbind(data, data[rev(seq_len(n))[-1], , drop = FALSE])
    extrapolate <- "cycle"
  }
  lo <- min(times)
  hi <- max(times)
  columns <- lapply(seq_len(ncol(data)), function(j) {
    y <- data[, j]
    if (length(y) == 1L) return(function(t) rep(y, length(t)))
    if (method == "linear") return(stats::approxfun(times, y, rule = 2))
    stats::splinefun(times, y, method = if (extrapolate == "cycle") "periodic" else "natural")
  })
  function(time) {
    if (!is.numeric(time) || length(time) != 1L || is.na(time)) stop_arg("time", "must be one number")
    if (time < lo || time > hi) {
      if (extrapolate == "constant" || lo == hi) {
        time <- min(max(time, lo), hi)
      } else if (extrapolate == "cycle") {
        time <- lo + (time - lo) %% (hi - lo)
      }
    }
    at <- vapply(columns, function(g) g(time), numeric(1))
    interp_values(keys, at, dev, subscene)
  }
}

# The key values as one numeric matrix, a row per key time: the user
# matrix's last column and bottom row, its rotation's quaternion, then log
# scale, log zoom and FOV. `cols` says where each lives.
interp_keys <- function(values) {
  parts <- list()
  cols <- list()
  add <- function(name, m) {
    start <- sum(vapply(parts, ncol, integer(1)))
    parts[[name]] <<- m
    cols[[name]] <<- start + seq_len(ncol(m))
  }
  if (!is.null(values$userMatrix)) {
    um <- values$userMatrix
    if (is.list(um)) um <- do.call(cbind, um)
    if (!is.numeric(um) || length(um) %% 16L != 0L || !length(um) || any(!is.finite(um))) {
      stop_arg("userMatrix", "must be 4 x 4 matrices: a list, a 4 x 4 x n array or a 4 x 4n matrix")
    }
    um <- array(as.double(um), c(4, 4, length(um) / 16))
    k <- dim(um)[3]
    q <- t(vapply(seq_len(k), function(i) quaternion_of(um[1:3, 1:3, i]), numeric(4)))
    for (i in seq_len(k)[-1]) {
      if (sum(q[i, ] * q[i - 1, ]) < 0) q[i, ] <- -q[i, ]
    }
    add("translation", t(matrix(um[, 4, ], 4)))
    add("perspective", t(matrix(um[4, 1:3, ], 3)))
    add("rotation", q)
  }
  if (!is.null(values$scale)) {
    s <- values$scale
    if (is.list(s)) s <- do.call(rbind, s)
    if (!is.numeric(s) || (is.matrix(s) && ncol(s) != 3L) || length(s) %% 3L != 0L ||
        any(!is.finite(s)) || any(s <= 0)) {
      stop_arg("scale", "must be positive 3-vectors: a list, or an n x 3 matrix")
    }
    add("scale", log(matrix(as.double(s), ncol = 3)))
  }
  for (name in c("zoom", "FOV")) {
    v <- values[[name]]
    if (is.null(v)) next
    if (is.list(v)) v <- unlist(v)
    if (!is.numeric(v) || !length(v) || any(!is.finite(v)) || (name == "zoom" && any(v <= 0))) {
      stop_arg(name, if (name == "zoom") "must be numbers > 0" else "must be finite numbers")
    }
    add(name, matrix(if (name == "zoom") log(as.double(v)) else as.double(v), ncol = 1))
  }
  counts <- vapply(parts, nrow, integer(1))
  if (length(unique(counts)) != 1L) {
    stop(sprintf("par3dinterp(): the values have different numbers of keys (%s)",
                 paste(sprintf("%s: %d", names(counts), counts), collapse = ", ")), call. = FALSE)
  }
  list(data = do.call(cbind, unname(parts)), cols = cols)
}

interp_values <- function(keys, at, dev, subscene) {
  cols <- keys$cols
  out <- list(dev = dev, subscene = subscene)
  if (!is.null(cols$rotation)) {
    m <- matrix(0, 4, 4)
    m[1:3, 1:3] <- quaternion_rotation(at[cols$rotation])
    m[4, 1:3] <- at[cols$perspective]
    m[, 4] <- at[cols$translation]
    out$userMatrix <- m
  }
  if (!is.null(cols$scale)) out$scale <- exp(at[cols$scale])
  if (!is.null(cols$zoom)) out$zoom <- exp(at[cols$zoom])
  if (!is.null(cols$FOV)) out$FOV <- at[cols$FOV]
  out
}

# The unit quaternion (w, x, y, z) of a 3 x 3 rotation matrix, from its
# largest diagonal term for accuracy (Shepperd's method).
quaternion_of <- function(r) {
  tr <- r[1, 1] + r[2, 2] + r[3, 3]
  q <- if (tr > 0) {
    s <- 2 * sqrt(1 + tr)
    c(s / 4, (r[3, 2] - r[2, 3]) / s, (r[1, 3] - r[3, 1]) / s, (r[2, 1] - r[1, 2]) / s)
  } else if (r[1, 1] >= r[2, 2] && r[1, 1] >= r[3, 3]) {
    s <- 2 * sqrt(max(0, 1 + r[1, 1] - r[2, 2] - r[3, 3]))
    c((r[3, 2] - r[2, 3]) / s, s / 4, (r[1, 2] + r[2, 1]) / s, (r[1, 3] + r[3, 1]) / s)
  } else if (r[2, 2] >= r[3, 3]) {
    s <- 2 * sqrt(max(0, 1 + r[2, 2] - r[1, 1] - r[3, 3]))
    c((r[1, 3] - r[3, 1]) / s, (r[1, 2] + r[2, 1]) / s, s / 4, (r[2, 3] + r[3, 2]) / s)
  } else {
    s <- 2 * sqrt(max(0, 1 + r[3, 3] - r[1, 1] - r[2, 2]))
    c((r[2, 1] - r[1, 2]) / s, (r[1, 3] + r[3, 1]) / s, (r[2, 3] + r[3, 2]) / s, s / 4)
  }
  if (any(!is.finite(q))) stop_arg("userMatrix", "must hold rotations")
  q / sqrt(sum(q^2))
}

quaternion_rotation <- function(q) {
  q <- q / sqrt(sum(q^2))
  w <- q[1]; x <- q[2]; y <- q[3]; z <- q[4]
  matrix(c(1 - 2 * (y^2 + z^2), 2 * (x * y + w * z), 2 * (x * z - w * y),
           2 * (x * y - w * z), 1 - 2 * (x^2 + z^2), 2 * (y * z + w * x),
           2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x^2 + y^2)), 3, 3)
}

# rgl's par3d("listeners"): the current subscene and those that share its
# mouse actions.
par3d_listeners <- function(dev = cur3d()) {
  if (rglvtk_device_cur() == 0L) open3d()
  if (dev == 0) dev <- cur3d()
  with_device(dev, function() {
    id <- currentSubscene3d()
    listeners <- vtk_call(rglvtk_subscene_info, id)$listeners
    if (length(listeners)) listeners else id
  })
}

#' Create a function to spin a scene at a fixed rate
#'
#' rgl's `spin3d()`: a function for [play3d()] and [movie3d()] that turns
#' the view about `axis` (in the scene's coordinates, applied after the
#' user matrix of the moment `spin3d()` was called) at `rpm` turns a
#' minute.
#'
#' @param axis The axis of rotation, 3 numbers.
#' @param rpm Turns per minute.
#' @param dev,subscene The device and subscenes to spin, as for
#'   [par3dinterp()].
#' @return A function with header `function(time, base = M)`, where `M` is
#'   `par3d("userMatrix")` when `spin3d()` was called, returning a list of
#'   `userMatrix` (`base` turned by `time * rpm * 2 * pi / 60` about `axis`),
#'   `dev` and `subscene`.
#' @seealso [play3d()], [movie3d()], [par3dinterp()].
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' spheres3d(rnorm(20), rnorm(20), rnorm(20), radius = 0.3, color = "lightblue")
#' spin <- spin3d(axis = c(1, 0, 0), rpm = 30)
#' round(spin(0.5)$userMatrix, 3)   # a quarter turn about x
#' if (!rgl.useNULL() && interactive())
#'   play3d(spin3d(axis = c(1, 0, 0), rpm = 30), duration = 2)
#' close3d()
#' @export
spin3d <- function(axis = c(0, 0, 1), rpm = 5, dev = cur3d(), subscene = par3d_listeners(dev)) {
  if (rglvtk_device_cur() == 0L) open3d()
  if (!is.numeric(axis) || length(axis) != 3L || any(!is.finite(axis)) || all(axis == 0)) {
    stop_arg("axis", "must be 3 finite numbers, not all 0")
  }
  rpm <- check_number(rpm, "rpm")
  force(dev)
  force(subscene)
  M <- par3d("userMatrix", dev = dev, subscene = subscene[1])
  function(time, base = M) {
    angle <- time * rpm * pi / 30
    list(userMatrix = base %*% rotation_matrix(angle, axis[1], axis[2], axis[3]),
         dev = dev, subscene = subscene)
  }
}

#' Play an animation of a scene
#'
#' rgl's `play3d()` and `movie3d()`. `play3d()` calls `f(time, ...)` again
#' and again with the seconds since it started (plus `startTime`) and sets
#' `par3d()` from the list it returns (for each of its `subscene`s, on its
#' `dev`), until `duration` has passed. On a window the animation plays
#' live; press Ctrl-C (Esc in R's GUIs) to stop it early, and the R
#' prompt returns. On an offscreen device it still calls `f` and sets the
#' view each frame. Between frames it gives R's event loop a millisecond or
#' so (at most about 60 frames a second), so the window stays responsive.
#'
#' `movie3d()` renders frame `i` at time `i / fps`, for `i` from `startTime *
#' fps` to `duration * fps`, into `dir` as `frames` followed by `i` in three
#' digits and `.png` (`movie000.png`, `movie001.png`, ...), then joins them
#' into `movie.type` in `dir`. With `convert = NULL` (the default) the magick
#' package does it if it is installed, otherwise ImageMagick as with `convert
#' = TRUE`, which runs ImageMagick's `magick` program or its `convert`. Video
#' types (`"mp4"`, `"webm"`, `"mkv"`, `"mov"`, `"avi"`) are made by `ffmpeg`
#' (ImageMagick would call it too). `convert = FALSE` makes no movie and
#' keeps the frames. A string is a shell command template, turned into the
#' command by `sprintf(convert, fps, frames, movie, type, duration, dir)` and
#' run in `dir`.
#'
#' What is needed and missing is checked before the first frame, and the
#' error names it. The movie is written under a temporary name and renamed
#' when it is complete, so an interrupted `movie3d()` leaves no broken
#' movie; with `clean = TRUE` it leaves no frames either. With `verbose =
#' TRUE` a progress bar (the cli package, when installed) shows the frames.
#' rglvtk has no WebGL export: `webshot` is accepted for rgl's scripts, and
#' the frames are always the device's own snapshots (rgl's `webshot =
#' FALSE`).
#'
#' @param f A function of time (and `...`) returning a list for `par3d()`,
#'   as [spin3d()] and [par3dinterp()] make, or `NULL` (nothing to set, as in
#'   rgl). It may also change the scene.
#' @param duration Seconds to play.
#' @param dev The device to play on; selected before each frame when given.
#' @param ... Passed to `f`.
#' @param startTime The time of the first frame.
#' @param fps Frames per second of the movie.
#' @param movie The movie's file name without its extension.
#' @param frames The start of the frames' file names.
#' @param dir The directory for frames and movie.
#' @param convert How to make the movie: `NULL`, `TRUE`, `FALSE` or a
#'   command template (see Details).
#' @param clean Whether to delete the frames afterwards (with `convert`
#'   `NULL` or `TRUE`).
#' @param verbose Whether to report progress, the command and the file.
#' @param top Whether to raise the window before each frame
#'   ([rgl.bringtotop()]).
#' @param type The movie's file type, its extension: `"gif"`, `"mp4"`, ...
#' @param webshot Accepted for compatibility; see Details.
#' @return `play3d()`: `NULL`, invisibly. `movie3d()`: invisibly, the command
#'   that made the movie (the magick image when the magick package made
#'   it; `FALSE` with `convert = FALSE`).
#' @seealso [spin3d()], [par3dinterp()], [snapshot3d()].
#' @examples
#' open3d(windowRect = c(0, 0, 160, 160))
#' shade <- spheres3d(c(-1, 1), 0, 0, radius = 0.6, color = c("red", "blue"))
#' M <- par3d("userMatrix")
#' if (!rgl.useNULL() && interactive())
#'   play3d(par3dinterp(times = (0:2) * 0.5,
#'                      userMatrix = list(M, rotate3d(M, pi / 2, 1, 0, 0),
#'                                        rotate3d(M, pi / 2, 0, 1, 0))),
#'          duration = 2)
#' # Offscreen too: f is called and the view set, frame after frame
#' play3d(spin3d(rpm = 60), duration = 0.2)
#' # A movie of 4 frames (needs ImageMagick or the magick package)
#' if (nzchar(Sys.which("convert")) || requireNamespace("magick", quietly = TRUE)) {
#'   movie3d(spin3d(rpm = 30), duration = 0.6, fps = 5, dir = tempdir(), verbose = FALSE)
#'   file.exists(file.path(tempdir(), "movie.gif"))
#' }
#' close3d()
#' @export
play3d <- function(f, duration = Inf, dev = cur3d(), ..., startTime = 0) {
  if (!is.function(f)) stop_arg("f", "must be a function of time returning par3d() values")
  duration <- check_duration(duration, "duration", infinite_ok = TRUE)
  startTime <- check_number(startTime, "startTime")
  chosen <- !missing(dev)
  force(dev)
  if (chosen) check_count(dev, "dev")
  # The clock starts once the arguments are known: they may be asked for
  # interactively.
  start <- elapsed_seconds() - startTime
  repeat {
    frame_start <- elapsed_seconds()
    if (chosen && cur3d() != dev) set3d(dev, silent = TRUE)
    time <- frame_start - start
    if (time > duration) break
    if (cur3d() == 0L) stop("play3d(): no device is open (was it closed?)", call. = FALSE)
    apply_frame(f(time, ...))
    # Sys.sleep runs R's input handlers (the window's events) and is where
    # an interrupt stops the loop.
    Sys.sleep(max(0.001, 1 / 60 - (elapsed_seconds() - frame_start)))
  }
  invisible(NULL)
}

#' @rdname play3d
#' @export
movie3d <- function(f, duration, dev = cur3d(), ..., fps = 10, movie = "movie", frames = movie,
                    dir = tempdir(), convert = NULL, clean = TRUE, verbose = TRUE,
                    top = !rgl.useNULL(), type = "gif", startTime = 0, webshot = TRUE) {
  if (!is.function(f)) stop_arg("f", "must be a function of time returning par3d() values")
  if (missing(duration)) stop_arg("duration", "is missing: how many seconds should the movie last?")
  duration <- check_duration(duration, "duration", infinite_ok = FALSE)
  fps <- check_number(fps, "fps")
  if (fps <= 0) stop_arg("fps", "must be greater than 0")
  startTime <- check_number(startTime, "startTime")
  check_string(movie, "movie")
  check_string(frames, "frames")
  check_string(dir, "dir")
  if (!dir.exists(dir)) stop_arg("dir", sprintf("is not an existing directory: \"%s\"", dir))
  check_flag(clean, "clean")
  check_flag(verbose, "verbose")
  check_flag(top, "top")
  check_flag(webshot, "webshot")
  type <- check_string(type, "type")
  if (!is.null(convert) && !(is.logical(convert) && length(convert) == 1L && !is.na(convert)) &&
      !(is.character(convert) && length(convert) == 1L && !is.na(convert))) {
    stop_arg("convert", "must be NULL, TRUE, FALSE or a command template")
  }
  first <- round(startTime * fps)
  last <- floor(duration * fps + 1e-9)
  if (last < first) stop_arg("duration", "ends before 'startTime': there would be no frames")
  if (last - first >= 1e6) {
    stop_arg("duration", sprintf("with 'fps' = %g would make %s frames; at most 1e6",
                                 fps, format(last - first + 1)))
  }
  index <- first:last
  force(dev)
  if (cur3d() == 0L) stop("movie3d(): no device is open", call. = FALSE)
  check_count(dev, "dev")
  maker <- movie_maker(convert, type)

  dir <- normalizePath(dir)
  files <- sprintf("%s%03d.png", frames, index)
  output <- paste0(movie, ".", type)
  # Made in the session's temporary directory and copied into place whole
  # (as rgl.snapshot() writes): the movie's name may be as long as any file
  # name, and a symbolic link, a FIFO or a file's mode stay as they are.
  partial <- tempfile("movie-partial-", fileext = paste0(".", type))
  old_wd <- setwd(dir)
  on.exit(setwd(old_wd), add = TRUE)
  remove_frames <- clean && maker$kind %in% c("magick", "imagemagick", "ffmpeg")
  written <- character()
  # On any exit, normal or interrupted: no partial movie, and no frames if
  # they were to be cleaned.
  on.exit({
    # A frame still being written (an interrupt mid-loop) is in place first,
    # so that the cleaning below finds it.
    try(flush_snapshots(), silent = TRUE)
    unlink(partial)
    if (remove_frames) unlink(file.path(dir, written))
  }, add = TRUE)

  bar <- verbose && length(index) > 1L && requireNamespace("cli", quietly = TRUE)
  if (bar) {
    cli::cli_progress_bar("movie3d: writing frames", total = length(index), .envir = environment())
  }
  for (k in seq_along(index)) {
    if (cur3d() != dev) set3d(dev, silent = TRUE)
    if (cur3d() == 0L) stop("movie3d(): no device is open (was it closed?)", call. = FALSE)
    apply_frame(f(index[k] / fps, ...))
    if (top) rgl.bringtotop()
    # The frames are movie3d()'s own until it assembles them: each PNG is
    # written while the next frame is drawn, and snapshotWait() below puts
    # the last in place first.
    rgl.snapshot(files[k], top = FALSE, background = TRUE)
    written <- c(written, files[k])
    if (bar) {
      cli::cli_progress_update(.envir = environment())
    } else if (verbose) {
      cat(sprintf("Writing '%s'\r", files[k]))
      utils::flush.console()
    }
  }
  if (bar) cli::cli_progress_done(.envir = environment())
  else if (verbose) cat("\n")
  snapshotWait()

  result <- switch(maker$kind,
    none = FALSE,
    template = {
      # As rgl documents, a template need not use every value.
      command <- withCallingHandlers(sprintf(convert, fps, frames, movie, type, duration, dir),
        warning = function(w) {
          if (grepl("not used by format", conditionMessage(w))) invokeRestart("muffleWarning")
        })
      if (verbose) cat(sprintf("Executing: '%s'\n", command))
      status <- system(command)
      if (status != 0) stop(sprintf("movie3d(): the command '%s' failed (status %d)", command, status),
                            call. = FALSE)
      command
    },
    magick = {
      if (verbose) cat(sprintf("Will create: %s\n", file.path(dir, output)))
      # magick is suggested, not imported: its functions are looked up when it
      # is installed.
      magick <- function(name) getExportedValue("magick", name)
      image <- magick("image_animate")(magick("image_read")(files), fps = fps, loop = 1,
                                       dispose = "previous")
      magick("image_write")(image, partial)
      image
    },
    {
      if (verbose) cat(sprintf("Will create: %s\n", file.path(dir, output)))
      args <- if (maker$kind == "ffmpeg") ffmpeg_args(fps, frames, first, partial, type)
              else c("-delay", sprintf("1x%s", format(fps)), files, partial)
      # What is shown (and returned) names the frames by their range and
      # the movie by its final name.
      shown <- if (maker$kind == "ffmpeg") sub(partial, output, args, fixed = TRUE)
               else c(args[1:2], if (length(files) > 2L) c(files[1], "...", files[length(files)])
                                 else files, output)
      command <- paste(basename(maker$program), paste(shown, collapse = " "))
      if (verbose) cat(sprintf("Executing: '%s'\n", command))
      log <- suppressWarnings(system2(maker$program, shQuote(args), stdout = TRUE, stderr = TRUE))
      status <- attr(log, "status")
      if (!is.null(status) && status != 0 || !file.exists(partial)) {
        stop(sprintf("movie3d(): %s failed to make %s: %s", maker$program, output,
                     paste(utils::tail(log, 5), collapse = "\n")), call. = FALSE)
      }
      command
    })
  if (maker$kind %in% c("magick", "imagemagick", "ffmpeg")) {
    vtk_call(rglvtk_copy_file, partial, file.path(dir, output), "the movie", "movie")
    if (remove_frames && verbose) cat("Deleting frames\n")
  }
  invisible(result)
}

video_types <- c("mp4", "webm", "mkv", "mov", "avi")

# How the frames become a movie, decided before the first frame is drawn so
# that a missing program costs nothing. kind: none, template, magick,
# imagemagick or ffmpeg.
movie_maker <- function(convert, type) {
  if (isFALSE(convert)) return(list(kind = "none"))
  if (is.character(convert)) return(list(kind = "template"))
  if (tolower(type) %in% video_types) {
    ffmpeg <- Sys.which("ffmpeg")
    if (!nzchar(ffmpeg)) {
      stop(sprintf(paste("movie3d(type = \"%s\") needs the program 'ffmpeg', which is not",
                         "installed (Debian: apt-get install ffmpeg); type = \"gif\" needs only",
                         "ImageMagick or the magick package"), type), call. = FALSE)
    }
    return(list(kind = "ffmpeg", program = unname(ffmpeg)))
  }
  if (is.null(convert) && requireNamespace("magick", quietly = TRUE)) return(list(kind = "magick"))
  for (program in c("magick", "convert")) {
    path <- Sys.which(program)
    if (!nzchar(path)) next
    version <- tryCatch(suppressWarnings(system2(path, "--version", stdout = TRUE, stderr = TRUE)),
                        error = function(e) "")
    if (any(grepl("ImageMagick", version, fixed = TRUE))) {
      return(list(kind = "imagemagick", program = unname(path)))
    }
  }
  stop(paste0("movie3d() makes a ", type, " with the R package 'magick' or ImageMagick's 'magick' ",
              "or 'convert' program, and none of them was found (install.packages(\"magick\"), ",
              "or Debian: apt-get install imagemagick); convert = FALSE keeps just the frames"),
       call. = FALSE)
}

ffmpeg_args <- function(fps, frames, first, output, type) {
  args <- c("-y", "-loglevel", "error", "-framerate", format(fps), "-start_number", first,
            "-i", paste0(frames, "%03d.png"))
  # H.264 and VP9 want even sizes and, for players, 4:2:0 colour.
  if (tolower(type) %in% c("mp4", "mov", "mkv", "webm")) {
    args <- c(args, "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p")
  }
  c(args, output)
}

# Applies what an animation function returned: par3d() values for each of
# its subscenes, on its device. NULL changes nothing, as in rgl (?light3d's
# example animates its scene itself and returns NULL).
apply_frame <- function(values) {
  if (is.null(values)) return(invisible())
  if (!is.list(values)) stop("the animation function must return a list of par3d() values", call. = FALSE)
  dev <- values$dev
  subscenes <- values$subscene
  values$dev <- NULL
  values$subscene <- NULL
  if (!is.null(dev) && dev != 0 && dev != cur3d()) set3d(dev, silent = TRUE)
  if (is.null(subscenes)) subscenes <- currentSubscene3d()
  if (!length(values)) return(invisible())
  for (s in subscenes) par3d(values, subscene = s)
  invisible()
}

check_duration <- function(x, name, infinite_ok) {
  if (!is.numeric(x) || length(x) != 1L || is.na(x) || (!infinite_ok && !is.finite(x)) || x < 0) {
    stop_arg(name, if (infinite_ok) "must be a number >= 0 (Inf to play until interrupted)"
                   else "must be a finite number >= 0")
  }
  as.double(x)
}

elapsed_seconds <- function() proc.time()[[3]]
