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

  display <- Sys.getenv("DISPLAY")
  forced <- identical(getOption("rglvtk.display"), "private")
  reason <- if (forced) {
    'option rglvtk.display is "private"'
  } else if (!nzchar(display)) {
    "DISPLAY is not set"
  } else {
    vtk_call(rglvtk_display_connect, display)
  }
  if (!nzchar(reason)) return(rglvtk_display_info())

  if (isFALSE(offscreen)) {
    stop(sprintf(paste0("no X display for an on-screen window: %s.\n",
                        "Use offscreen = TRUE or NA to render on a private Xvfb."), reason),
         call. = FALSE)
  }
  xvfb <- xvfb_program()
  if (!nzchar(xvfb)) {
    stop(sprintf(paste0("no usable X display (%s), and Xvfb is not installed to render ",
                        "without one.\nInstall it (Debian/Ubuntu: apt-get install xvfb xauth) ",
                        "or set DISPLAY to a running X server with GLX."), reason),
         call. = FALSE)
  }
  if (!forced && nzchar(display)) {
    message(sprintf("rglvtk: %s; rendering offscreen on a private Xvfb instead", reason))
  }
  vtk_call(rglvtk_display_start_private, xvfb, file.path(tempdir(), "rglvtk-xvfb.log"))
  rglvtk_display_info()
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
