# Classic RGL's device-level functions that old scripts call: reading the
# frame back, the projection and coordinate conversions, vector export and
# raising the window.

#' Read the pixels of the current frame
#'
#' Reads components of the current device's frame straight from its
#' framebuffer (rendering it first if the scene changed since it was last
#' drawn), as classic RGL's `rgl.pixels()` does.
#'
#' Values are scaled to \[0, 1\]: the colour components are the frame's 8-bit
#' values divided by 255, exactly what [rgl.snapshot()] writes (the frame as
#' drawn, never supersampled by `rgl.quality(antialias = "ssaa")`);
#' `"alpha"` is 1 everywhere (the window is cleared opaque, as in RGL);
#' `"depth"` is the depth buffer, 1 where nothing was drawn and the window
#' depth of the nearest surface elsewhere (see [rgl.user2window()]);
#' `"luminance"` is the sum of red, green and blue, truncated at 1 (OpenGL's
#' `GL_LUMINANCE`). Components may be abbreviated.
#'
#' As in RGL the result is indexed `[x, y]` from the bottom-left corner of
#' the block: the first index runs from left to right, the second from the
#' bottom up (so `t(m)[nrow:1, ]` is the picture as a PNG stores it).
#'
#' @param component Which components: any of `"red"`, `"green"`, `"blue"`,
#'   `"alpha"`, `"depth"`, `"luminance"`.
#' @param viewport The block to read: `c(x, y, width, height)` in pixels,
#'   from the bottom-left corner of the window; `NULL` (the default) is the
#'   whole window, `c(0, 0, width, height)`. It must lie inside the window.
#' @param top Whether to raise the window first ([rgl.bringtotop()]).
#' @return With one component, a `width` x `height` matrix (dimensions of
#'   length 1 dropped, as RGL does); with several, an array of dimension
#'   `c(width, height, length(component))` whose third dimension is named
#'   after the components.
#' @seealso [rgl.snapshot()], [rgl.user2window()]
#' @examples
#' rgl.open(width = 64, height = 48, offscreen = TRUE)
#' rgl.viewpoint(fov = 0)
#' rgl.quads(c(-1, 0, 0, -1), c(-1, -1, 1, 1), rep(0, 4), color = "red", lit = FALSE)
#' red <- rgl.pixels("red")
#' dim(red)                 # 64 48
#' range(which(rowSums(red) > 0))  # the x positions the quad covers, from the left
#' depth <- rgl.pixels("depth")
#' table(depth == 1)        # empty pixels have depth 1
#' str(rgl.pixels(c("red", "depth"), viewport = c(10, 10, 4, 3)))
#' rgl.close()
#' @export
rgl.pixels <- function(component = c("red", "green", "blue"), viewport = NULL, top = TRUE) {
  component <- check_components(component)
  top <- check_flag(top, "top")
  ensure_device()
  size <- unname(rglvtk_projection()$view[3:4])
  viewport <- if (is.null(viewport)) c(0L, 0L, size) else check_viewport(viewport, "viewport", size)
  if (top) vtk_call(rglvtk_bringtotop)
  n <- viewport[3] * viewport[4]
  result <- array(NA_real_, dim = c(viewport[3], viewport[4], length(component)),
                  dimnames = list(NULL, NULL, component))
  if (n > 0) {
    colour <- any(component != "depth")
    depth <- any(component == "depth")
    read <- vtk_call(rglvtk_pixels, viewport[1], viewport[2], viewport[3], viewport[4],
                     colour, depth)
    rgba <- if (colour) matrix(as.integer(read$rgba), nrow = 4L) / 255
    for (i in seq_along(component)) {
      result[, , i] <- switch(component[i],
        red = rgba[1, ], green = rgba[2, ], blue = rgba[3, ], alpha = rgba[4, ],
        luminance = pmin(1, colSums(rgba[1:3, , drop = FALSE])),
        depth = read$depth)
    }
  }
  if (length(component) > 1L) result else result[, , 1]
}

check_components <- function(x, name = "component") {
  choices <- c("red", "green", "blue", "alpha", "depth", "luminance")
  if (!is.character(x) || length(x) == 0L || anyNA(x)) {
    stop_arg(name, sprintf("must be one or more of %s", paste0('"', choices, '"', collapse = ", ")))
  }
  hit <- pmatch(tolower(x), choices, duplicates.ok = TRUE)
  if (anyNA(hit)) {
    stop_arg(name, sprintf("must be one or more of %s, not \"%s\"",
                           paste0('"', choices, '"', collapse = ", "), x[is.na(hit)][1]))
  }
  choices[hit]
}

#' Convert between user and window coordinates
#'
#' `rgl.projection()` returns the current device's camera as classic RGL
#' (and OpenGL) describe it: the modelview matrix `model` (user coordinates
#' to eye coordinates), the projection matrix `proj` (eye to clip
#' coordinates, depth from -1 at the near plane to 1 at the far plane) and
#' the viewport `view`, `c(x, y, width, height)` in pixels. They are
#' computed from the device's viewpoint and the bounding sphere of its data
#' (the same camera VTK draws with; VTK's own camera styles of
#' `rgl.open(interactor = )` move VTK's camera without changing the
#' viewpoint, until the next change of the scene).
#'
#' `rgl.user2window()` projects user coordinates to window coordinates,
#' `rgl.window2user()` goes back. Window coordinates run from 0 to 1 over
#' the viewport: x from the left to the right edge, y from the bottom to the
#' top, and z, the depth, from 0 at the near plane to 1 at the far plane --
#' the values [rgl.pixels()]`("depth")` reads. Points inside the view have
#' all three in \[0, 1\]. As in rgl, x and y are then moved by the
#' viewport's offset in viewport widths and heights (`view["x"] /
#' view["width"]`, `view["y"] / view["height"]`): nothing for a viewport at
#' the window's bottom-left corner, as the root subscene's. They use
#' [par3d()]'s `modelMatrix`, `projMatrix` and `viewport`.
#'
#' @param x,y,z Coordinates, in any form [grDevices::xyz.coords()] accepts
#'   (recycled to a common length).
#' @param projection The camera to use, as returned by `rgl.projection()`.
#' @return `rgl.projection()`: a list with `model` and `proj` (4 x 4
#'   matrices) and `view` (an integer vector named `x`, `y`, `width`,
#'   `height`). The conversions: a matrix with one row per point and columns
#'   x, y and z.
#' @seealso [rgl.viewpoint()], [rgl.pixels()]
#' @examples
#' rgl.open(width = 100, height = 80, offscreen = TRUE)
#' rgl.points(c(-1, 1), c(-1, 1), c(0, 0))
#' rgl.viewpoint(theta = 30, phi = 20)
#' p <- rgl.projection()
#' p$view
#' w <- rgl.user2window(0, 0, 0)  # the centre of the data: mid-window
#' w
#' rgl.window2user(w)             # back to (0, 0, 0)
#' # A square in the middle of the window, half way into the depth range:
#' rgl.window2user(c(0.25, 0.75, 0.75, 0.25), c(0.25, 0.25, 0.75, 0.75), 0.5)
#' rgl.close()
#' @name rgl.user2window
NULL

#' @rdname rgl.user2window
#' @export
rgl.projection <- function() {
  ensure_device()
  vtk_call(rglvtk_projection)
}

#' @rdname rgl.user2window
#' @export
rgl.user2window <- function(x, y = NULL, z = NULL, projection = rgl.projection()) {
  xyz <- check_coordinates(x, y, z)
  projection <- check_projection(projection)
  if (length(xyz$x) == 0L) return(matrix(numeric(), 0L, 3L))
  points <- rbind(xyz$x, xyz$y, xyz$z, 1)
  clip <- projection$proj %*% projection$model %*% points
  ndc <- clip[1:3, , drop = FALSE] / rep(clip[4, ], each = 3)
  out <- t((ndc + 1) / 2)
  out[, 1:2] <- out[, 1:2] + rep(viewport_shift(projection), each = nrow(out))
  dimnames(out) <- NULL
  out
}

#' @rdname rgl.user2window
#' @export
rgl.window2user <- function(x, y = NULL, z = 0, projection = rgl.projection()) {
  xyz <- check_coordinates(x, y, z)
  projection <- check_projection(projection)
  if (length(xyz$x) == 0L) return(matrix(numeric(), 0L, 3L))
  shift <- viewport_shift(projection)
  ndc <- rbind(2 * (xyz$x - shift[1]) - 1, 2 * (xyz$y - shift[2]) - 1, 2 * xyz$z - 1, 1)
  homogeneous <- solve(projection$proj %*% projection$model, ndc)
  out <- t(homogeneous[1:3, , drop = FALSE] / rep(homogeneous[4, ], each = 3))
  dimnames(out) <- NULL
  out
}

# rgl adds the viewport's offset, in viewport widths and heights, to the
# window coordinates (0 for a viewport at the window's corner).
viewport_shift <- function(projection) {
  v <- as.numeric(projection$view)
  c(v[1] / v[3], v[2] / v[4])
}

# Coordinates for the conversions: numeric, through xyz.coords(), recycled.
check_coordinates <- function(x, y, z) {
  if (missing(x) || is.null(x)) stop_arg("x", "must hold coordinates, not NULL")
  for (arg in list(list(x, "x"), list(y, "y"), list(z, "z"))) {
    v <- arg[[1]]
    if (!is.null(v) && !is.list(v) && !is.matrix(v) && !is.numeric(v)) {
      stop_arg(arg[[2]], sprintf("must be numeric, not %s", class(v)[1]))
    }
  }
  xyz <- tryCatch(grDevices::xyz.coords(x, y, z, recycle = TRUE),
                  error = function(e) stop(conditionMessage(e), call. = FALSE))
  for (k in c("x", "y", "z")) {
    if (!is.numeric(xyz[[k]])) stop_arg(k, "must be numeric")
  }
  if (length(xyz$x) != length(xyz$y) || length(xyz$x) != length(xyz$z)) {
    stop_arg("x", "must give x, y and z coordinates of the same number of points")
  }
  xyz
}

#' Save the current device's picture as vector graphics
#'
#' Writes the scene of the current device to `filename` through VTK's GL2PS
#' exporter, as classic RGL's `rgl.postscript()` wrote it through GL2PS: the
#' shapes' faces, lines and points as vector primitives sorted back to
#' front, text as text. The file is written the way [rgl.snapshot()] writes
#' its PNG (see "The file written" there): complete or not at all, never
#' replacing a link, device or FIFO; except that GL2PS writes its file by
#' name, so the temporary file is always a named one,
#' `.rglvtk-<pid>-XXXXXX.<ext>`, which an export killed mid-write leaves
#' behind until a later snapshot or export in that directory removes it (once
#' nobody has written it for a minute).
#'
#' VTK 9's own exporter only writes text as vectors and puts every 3D shape
#' into a raster image; rglvtk hands GL2PS the shapes' triangles, lines and
#' points itself, lit on the CPU as VTK lights them (per vertex, so smooth
#' shading is approximated by GL2PS's shaded triangles). Spheres are exported
#' as meshes (whatever `rgl.quality(spheres = )` says; the setting and the
#' picture are left as they were). GL2PS has no blending: translucent
#' shapes come out opaque. Textures and fog are not exported. The
#' background colour and a background sphere are a raster image in PS, EPS
#' and PDF files; SVG files get a rectangle in the background colour (the
#' GL2PS library Debian ships cannot embed images in SVG). PDFs with text are
#' sorted by depth per primitive instead of by a BSP tree (GL2PS 1.4.2
#' garbles text in BSP-sorted PDFs), which can misorder faces that cross or
#' overlap closely; `drawText = FALSE` or `fmt = "eps"` keep the exact order.
#'
#' @param filename Path of the file to write (`~` is expanded). The
#'   extension is not added.
#' @param fmt `"eps"` (the default), `"ps"`, `"pdf"`, `"svg"` or `"tex"`
#'   (the text only, as a LaTeX `picture` that includes the graphics from a
#'   file of the same name without extension, e.g. one written with
#'   `fmt = "eps"` and `drawText = FALSE`). Classic RGL's `"pgf"` is not
#'   offered by VTK's exporter and is an error.
#' @param drawText Whether to write text (`rgl.texts()` and the bounding box
#'   labels).
#' @return `filename`, invisibly.
#' @seealso [rgl.snapshot()]
#' @examples
#' rgl.open(width = 200, height = 150, offscreen = TRUE)
#' rgl.spheres(0, 0, 0, radius = 1, color = "red")
#' rgl.texts(0, 1.3, 0, "a sphere", color = "yellow")
#' f <- tempfile(fileext = ".pdf")
#' rgl.postscript(f, fmt = "pdf")
#' file.size(f) > 0
#' g <- tempfile(fileext = ".svg")
#' rgl.postscript(g, fmt = "svg")
#' any(grepl("<text", readLines(g)))
#' rgl.close()
#' @export
rgl.postscript <- function(filename, fmt = "eps", drawText = TRUE) {
  filename <- check_string(filename, "filename")
  fmt <- check_choice(fmt, "fmt", c("eps", "ps", "pdf", "svg", "tex", "pgf"))
  if (fmt == "pgf") {
    stop_arg("fmt", "\"pgf\" is not offered by VTK's GL2PS exporter; use \"eps\", \"ps\", \"pdf\", \"svg\" or \"tex\"")
  }
  drawText <- check_flag(drawText, "drawText")
  ensure_device()
  vtk_call(rglvtk_postscript, path.expand(filename), fmt, drawText)
  invisible(filename)
}

#' Raise the current device's window
#'
#' Puts the current device's window on top of the other windows of its X
#' display, as classic RGL's `rgl.bringtotop()` does (a window manager may
#' refuse: some prevent focus stealing). Offscreen devices have no window:
#' for them it does nothing.
#'
#' @param stay Whether the window should stay on top. As in RGL on X11, this
#'   is not implemented: `TRUE` gives a warning and the window is raised
#'   once.
#' @return `NULL`, invisibly.
#' @seealso [rgl.open()], [rgl.pixels()]
#' @examples
#' rgl.open(width = 64, height = 64, offscreen = TRUE)
#' rgl.bringtotop()  # nothing to raise offscreen
#' rgl.close()
#' @export
rgl.bringtotop <- function(stay = FALSE) {
  stay <- check_flag(stay, "stay")
  ensure_device()
  if (stay) warning("'stay' is not implemented on X11; the window is raised once", call. = FALSE)
  vtk_call(rglvtk_bringtotop)
  invisible(NULL)
}
