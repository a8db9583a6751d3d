# Finding a display VTK can render on, before any VTK window exists.
#
# VTK's X render window calls abort() -- killing R and the user's unsaved
# work -- when DISPLAY is unset, unreachable or lacks GLX. So the C++ layer
# opens and checks the connection itself (XOpenDisplay + GLX) and hands it to
# every window. Without a usable display rglvtk starts a private Xvfb and
# renders offscreen on it.

ensure_display <- function(offscreen) {
  info <- rglvtk_display_info()
  if (info$connected) return(info)

  timeout <- display_timeout()
  choice <- display_choice()
  forced <- identical(choice, "private")
  named <- !is.null(choice) && !forced
  display <- if (named) choice else Sys.getenv("DISPLAY")
  reason <- if (forced) {
    'option rglvtk.display is "private"'
  } else if (!nzchar(display)) {
    "DISPLAY is not set"
  } else {
    vtk_call(rglvtk_display_connect, display, timeout)
  }
  if (!nzchar(reason)) return(rglvtk_display_info())

  if (named) {
    # The user asked for this display: no silent fallback.
    stop(sprintf("options(rglvtk.display = \"%s\") names a display that cannot be used: %s",
                 choice, reason), call. = FALSE)
  }
  if (isFALSE(offscreen)) {
    stop(sprintf(paste0("no X display for an on-screen window (offscreen = FALSE): %s.\n",
                        "Use offscreen = TRUE or NA to render on a private Xvfb."), reason),
         call. = FALSE)
  }
  xvfb <- xvfb_program()
  if (!nzchar(xvfb)) {
    stop(sprintf(paste0("no usable X display (%s), and Xvfb is not installed to render ",
                        "without one.\nInstall it (Debian/Ubuntu: apt-get install xvfb xauth), ",
                        "set DISPLAY to a running X server with GLX, or name the Xvfb ",
                        "program with options(rglvtk.xvfb = path)."), reason),
         call. = FALSE)
  }
  if (!forced && nzchar(display)) {
    warning(sprintf("rglvtk: DISPLAY=%s cannot be used: %s; rendering offscreen on a private Xvfb instead",
                    display, reason), call. = FALSE)
  }
  # Our own server, just started: it gets at least the 15 s Xvfb had to start.
  tryCatch(
    vtk_call(rglvtk_display_start_private, xvfb, file.path(tempdir(), "rglvtk-xvfb.log"),
             max(timeout, 15)),
    error = function(e) {
      stop(sprintf("%s (the Xvfb %s)", conditionMessage(e),
                   if (is.null(getOption("rglvtk.xvfb"))) "found on the PATH"
                   else "named by options(rglvtk.xvfb)"), call. = FALSE)
    })
  rglvtk_display_info()
}

# options(rglvtk.display): NULL (DISPLAY, with a private Xvfb as fallback),
# "private", or the name of a display that must be used.
display_choice <- function() {
  choice <- getOption("rglvtk.display")
  if (is.null(choice)) return(NULL)
  if (!is.character(choice) || length(choice) != 1L || is.na(choice) || !nzchar(choice)) {
    stop(sprintf(paste0("options(rglvtk.display = %s) must be \"private\" or the name of an ",
                        "X display such as \":0\""), paste(deparse(choice), collapse = "")),
         call. = FALSE)
  }
  choice
}

# Seconds to wait for an X server to answer: XOpenDisplay alone would wait
# for ever on one that accepts connections but never replies.
display_timeout <- function() {
  check_number(getOption("rglvtk.display.timeout", 5), "rglvtk.display.timeout",
               min = 0.01, max = 3600)
}

xvfb_program <- function() {
  chosen <- getOption("rglvtk.xvfb")
  if (!is.null(chosen) && !(is.character(chosen) && length(chosen) == 1L && !is.na(chosen) &&
                            nzchar(chosen) && file.exists(chosen))) {
    stop(sprintf("options(rglvtk.xvfb = %s) names no program; set it to the path of Xvfb",
                 paste(deparse(chosen), collapse = "")), call. = FALSE)
  }
  program <- getOption("rglvtk.xvfb", unname(Sys.which("Xvfb")))
  if (!is.character(program) || length(program) != 1L || is.na(program)) return("")
  if (nzchar(program) && !file.exists(program)) return("")
  program
}
