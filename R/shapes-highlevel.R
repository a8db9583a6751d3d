#' Spheres
#'
#' Adds spheres with centres `x, y, z` to the current device's scene (a
#' device is opened if none is). `radius`, `color` and `alpha` are recycled,
#' one value per sphere. A sphere with a missing or infinite centre or radius
#' is dropped; so, with a warning, is one whose centre or radius lies beyond
#' +-1e35 (see [rgl.points()]). The scene's bounds, which the view frames,
#' include the radii. About 270 bytes a sphere are needed (420 a sprite):
#' more than the memory available is an error saying how much.
#'
#' Spheres are drawn as exact imposters (each ray-cast per pixel on the GPU:
#' round at any size, and fast for many spheres). Textured spheres, spheres
#' whose front is not `"fill"`, and sets reaching beyond +-1e18 (too far for
#' the imposters' single precision) are drawn as meshes of 16 rings and
#' 32 segments instead; textures are mapped spherically (the image's width
#' around the equator, its height from pole to pole).
#'
#' @inheritParams rgl.primitives
#' @param ... Material arguments, see [rgl.material()]: `color` and `alpha`
#'   are recycled over the items.
#' @param radius Radii, recycled; finite and >= 0.
#' @return The id of the new shape, invisibly.
#' @examples
#' rgl.open(width = 200, height = 200, offscreen = TRUE)
#' rgl.spheres(rnorm(20), rnorm(20), rnorm(20), radius = runif(20, 0.1, 0.4),
#'             color = rainbow(20))
#' rgl.snapshot(tempfile(fileext = ".png"))
#' rgl.close()
#' @export
rgl.spheres <- function(x, y = NULL, z = NULL, radius = 1, ...) {
  xyz <- check_xyz(x, y, z)
  if (!is.numeric(radius) || length(radius) == 0L) {
    stop_arg("radius", "must be numbers >= 0")
  }
  if (any(radius < 0, na.rm = TRUE)) stop_arg("radius", "must be >= 0")
  material <- material_from_dots(...)
  ensure_device()
  invisible(vtk_call(rglvtk_spheres_add, xyz$x, xyz$y, xyz$z, as.double(radius),
                     material$color, material$alpha, material))
}

#' Surface from a height field
#'
#' Adds the surface over the grid `x` by `z` with heights `y` (R's
#' [graphics::persp()] convention turned upright: y is up). One vertex per
#' grid node, so lighting is smooth across the quads; `color` and `alpha` are
#' recycled over the nodes in the order of `y`. A quad touching a missing
#' height leaves a hole and nothing else: normals are computed from the quads
#' that remain. The front of every quad faces up, whichever way `x` and `z`
#' run. With `smooth = FALSE` each quad takes the colour of its `(i, j)`
#' corner. A value beyond +-1e35 counts as missing, with a warning (see
#' [rgl.points()]). About 190 bytes a grid node are needed: more than the
#' memory available is an error saying how much.
#'
#' A `texture` is mapped onto the x-z plane so that it spans the grid, its
#' top row at the smallest `z` (far away in the default view).
#'
#' @param x,z Grid vectors (at least 2 values each).
#' @param y A `length(x)` by `length(z)` matrix of heights, or (as classic
#'   RGL takes it) a vector of `length(x) * length(z)` heights in that order.
#' @param ... Material arguments, see [rgl.material()].
#' @return The id of the new shape, invisibly.
#' @examples
#' # Maunga Whau (R's volcano data); example(rgl.surface) leaves it open for
#' # the round flight of the thesis (see the vignette).
#' if (rgl.cur() == 0) rgl.open(width = 480, height = 360)
#' rgl.clear()
#' rgl.clear("lights")
#' rgl.light(theta = 40, phi = 50, specular = "grey30")
#' rgl.light(theta = -120, phi = 15, diffuse = "grey40", specular = "black")
#' y <- 2 * datasets::volcano
#' x <- 10 * seq_len(nrow(y))
#' z <- 10 * seq_len(ncol(y))
#' colours <- grDevices::terrain.colors(64)[cut(y, 64)]
#' rgl.surface(x, z, y, color = colours, specular = "grey15", shininess = 30)
#' rgl.viewpoint(theta = 25, phi = 30, fov = 50)
#' rgl.snapshot(tempfile(fileext = ".png"))
#' @export
rgl.surface <- function(x, z, y, ...) {
  for (arg in list(list(x, "x"), list(z, "z"))) {
    if (!is.numeric(arg[[1]]) || is.matrix(arg[[1]]) || length(arg[[1]]) < 2L) {
      stop_arg(arg[[2]], "must be a numeric vector of at least 2 grid values")
    }
  }
  if (!is.numeric(y) && !(is.logical(y) && all(is.na(y)))) stop_arg("y", "must be numeric")
  # Classic RGL also takes the heights as a plain vector in the matrix's
  # order (x varying fastest).
  dims <- if (is.matrix(y)) dim(y) else length(y)
  fits <- if (is.matrix(y)) identical(as.integer(dims), c(length(x), length(z))) else
    length(y) == length(x) * length(z)
  if (!fits) {
    stop_arg("y", sprintf(paste("must be a %d x %d matrix (length(x) x length(z)) or a vector",
                                "of %d heights, not %s"),
                          length(x), length(z), length(x) * length(z),
                          paste(dims, collapse = " x ")))
  }
  material <- material_from_dots(...)
  ensure_device()
  invisible(vtk_call(rglvtk_surface_add, as.double(x), as.double(z), as.double(y),
                     material$color, material$alpha, material, FALSE, list()))
}

#' Text labels
#'
#' Adds labels that always face the viewer, anchored at `x, y, z`, in
#' VTK's FreeType text at a fixed pixel size. `adj` places them as R's
#' [graphics::text()] does: `adj = 0` starts the text at its anchor, `1` ends
#' it there, `0.5` (the default) centres it; a second value does the same
#' vertically (bottom 0, centre 0.5, top 1). The thesis's `justify = "left"`,
#' `"center"`, `"right"` still works and means `adj = 0`, `0.5`, `1`. One
#' colour and alpha per label, recycled. Text is UTF-8 (Greek, accents and
#' other scripts the font covers); the font is DejaVu Sans where it is
#' installed (`options(rglvtk.font = path)` names another TrueType file, and
#' `options(rglvtk.text.size = 16)` sets the size in pixels). A label whose
#' text is `NA` or whose anchor is not finite is skipped. A label may hold at
#' most 10,000 characters (a longer one is an error naming `text`; the bounding
#' box's `xlab`, `ylab`, `zlab` likewise). All labels of a call are drawn
#' together: each distinct string is rendered once, and the labels of a call are
#' one mesh (`inst/bench/labels.R` measures them).
#'
#' @inheritParams rgl.primitives
#' @param ... Material arguments, see [rgl.material()]: `color` and `alpha`
#'   are recycled over the items.
#' @param text Labels, recycled to the number of anchors; UTF-8 (invalid UTF-8
#'   is an error), each at most 10,000 characters.
#' @param adj Horizontal adjustment, or horizontal and vertical (classic
#'   RGL's argument; the vertical one defaults to 0.5).
#' @param justify The thesis's `"left"`, `"center"` (or `"centre"`) or
#'   `"right"`, used when `adj` is not given.
#' @return The id of the new shape, invisibly.
#' @examples
#' rgl.open(width = 200, height = 120, offscreen = TRUE)
#' rgl.texts(c(-1, 1), c(0, 0), c(0, 0), c("alpha", "\u03b1\u03b2\u03b3"),
#'           color = c("white", "yellow"))
#' rgl.texts(0, -0.5, 0, "left end at the anchor", adj = 0)
#' rgl.snapshot(tempfile(fileext = ".png"))
#' rgl.close()
#' @export
rgl.texts <- function(x, y = NULL, z = NULL, text, adj = 0.5, justify, ...) {
  xyz <- check_xyz(x, y, z)
  if (missing(text) || length(text) == 0L) stop_arg("text", "must hold at least one label")
  text <- check_labels(text, "text")
  n <- length(xyz$x)
  if (n %% length(text) != 0L && n > 0) {
    stop_arg("text", sprintf("has %d labels, which do not recycle to %d anchors",
                             length(text), n))
  }
  # About 2 KB a label at the first render's peak (1e6 labels measured):
  # said before R copies the labels.
  check_mesh_memory(n, 2200, "labels ('x', 'y', 'z')")
  text <- rep_len(text, n)
  if (!missing(justify)) {
    if (!missing(adj)) stop("give 'adj' or 'justify', not both", call. = FALSE)
    if (identical(justify, "centre")) justify <- "center"
    justify <- check_choice(justify, "justify", c("left", "center", "right"))
    adj <- c(left = 0, center = 0.5, right = 1)[[justify]]
  }
  adj <- check_adj(adj)
  material <- material_from_dots(...)
  size <- text_size()
  ensure_device()
  invisible(vtk_call(rglvtk_texts_add, xyz$x, xyz$y, xyz$z, text, adj, material$color,
                     material$alpha, material, font_file(), size))
}

# Label height in pixels, for texts and bbox labels.
text_size <- function() {
  check_count(getOption("rglvtk.text.size", 16), "rglvtk.text.size", min = 4, max = 512)
}

# A TrueType font with Greek: VTK's built-in Arial has none.
font_file <- function() {
  chosen <- getOption("rglvtk.font")
  if (is.character(chosen) && length(chosen) == 1L && file.exists(chosen)) return(chosen)
  candidates <- c("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                  "/usr/share/fonts/TTF/DejaVuSans.ttf",
                  "/usr/share/fonts/dejavu/DejaVuSans.ttf",
                  "/usr/local/share/fonts/DejaVuSans.ttf")
  hit <- candidates[file.exists(candidates)]
  if (length(hit)) hit[1] else ""
}
