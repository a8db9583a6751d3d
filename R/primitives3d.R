#' Points, lines, triangles and quads, the rgl 1.x way
#'
#' rgl 1.x's primitive shapes, drawn on the current device (one is opened
#' with [open3d()] if none is): `points3d()` a point per vertex, `lines3d()`
#' a line strip through the vertices in order, `segments3d()` a segment per
#' pair of vertices, `triangles3d()` a triangle per three, `quads3d()` a
#' quadrilateral per four. Unlike the `rgl.*` functions they start from the
#' persistent material of [material3d()] (black after [open3d()]); the
#' material arguments in `...` change it for this call only. Points are
#' `size` pixels big (rgl's default 3), lines `lwd` pixels wide (default 1).
#'
#' A vertex with a missing or infinite coordinate drops only what uses it:
#' in `lines3d()` it breaks the strip, as in rgl.
#'
#' @param x,y,z Coordinates, as [grDevices::xyz.coords()] takes them.
#' @param ... Material arguments, see [material3d()]; and, as in rgl,
#'   `indices`, vertex numbers that say which of the vertices to use (again),
#'   as a mesh's do; for `triangles3d()` and `quads3d()` also `normals` (one
#'   per vertex, anything [grDevices::xyz.coords()] takes; lit faces are
#'   shaded with them) and `texcoords` (one pair per vertex, anything
#'   [grDevices::xy.coords()] takes; `(0, 0)` is the texture's lower left).
#' @return The id of the new shape, invisibly (`integer(0)` when there is
#'   nothing to draw).
#' @seealso [material3d()], [open3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' triangles3d(c(-1, 1, 0), c(-1, -1, 1), 0, color = c("red", "green", "blue"))
#' quads3d(c(-1, 1, 1, -1), c(-1, -1, 1, 1), -0.5, color = "grey60", alpha = 0.5)
#' lines3d(c(-1, 0, 1), c(1.2, 1.5, 1.2), 0, lwd = 3, color = "purple")
#' segments3d(c(-1, 1, -1, 1), c(-1.3, -1.3, -1.5, -1.5), 0)
#' points3d(rnorm(50, sd = 0.3), rnorm(50, sd = 0.3), 0.2, size = 5)
#' # A square of two triangles sharing two vertices, shaded by its normals.
#' quads <- cbind(c(-1, 1, 1, -1), c(1.6, 1.6, 2.2, 2.2), 0)
#' triangles3d(quads, indices = c(1, 2, 3, 1, 3, 4), color = "orange",
#'             normals = cbind(c(-1, 1, 1, -1), 0, 1))
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @name primitives3d
NULL

#' @rdname primitives3d
#' @export
points3d <- function(x, y = NULL, z = NULL, ...) {
  add_primitive3d("points", x, y, z, ..., width = "size")
}

#' @rdname primitives3d
#' @export
lines3d <- function(x, y = NULL, z = NULL, ...) {
  xyz <- check_xyz(x, y, z, recycle = TRUE)
  parts <- split_primitive_attributes(list(...))
  material <- do.call(material3d_call, c(parts$material, list(width = "lwd")))
  attrs <- parts$attributes
  refuse_face_attributes(attrs, "lines3d")
  # With `indices` the strip goes through those vertices, each with its colour.
  vertex <- if (is.null(attrs$indices)) seq_along(xyz$x) else check_indices(attrs$indices, length(xyz$x))
  n_given <- length(xyz$x)
  xyz <- lapply(xyz, `[`, vertex)
  n <- length(vertex)
  if (n < 2L) return(invisible(integer(0)))
  # The strip as segments: vertex i to i + 1.
  from <- seq_len(n - 1L)
  pairs <- as.vector(rbind(from, from + 1L))
  # Colours and alphas recycle over the given vertices, then follow them.
  per_vertex <- function(v) rep_len(seq_along(v), n_given)[vertex][pairs]
  material$color <- material$color[, per_vertex(material$color[1, ]), drop = FALSE]
  material$alpha <- material$alpha[per_vertex(material$alpha)]
  invisible(vtk_call(rglvtk_shape_add, "lines", xyz$x[pairs], xyz$y[pairs], xyz$z[pairs],
                     material$color, material$alpha, material))
}

#' @rdname primitives3d
#' @export
segments3d <- function(x, y = NULL, z = NULL, ...) {
  add_primitive3d("lines", x, y, z, ..., width = "lwd")
}

#' @rdname primitives3d
#' @export
triangles3d <- function(x, y = NULL, z = NULL, ...) {
  add_primitive3d("triangles", x, y, z, ...)
}

#' @rdname primitives3d
#' @export
quads3d <- function(x, y = NULL, z = NULL, ...) {
  add_primitive3d("quads", x, y, z, ...)
}

add_primitive3d <- function(kind, x, y, z, ..., width = "faces") {
  # rgl recycles a scalar coordinate: quads3d(x, y, 0).
  xyz <- check_xyz(x, y, z, recycle = TRUE)
  per <- c(points = 1L, lines = 2L, triangles = 3L, quads = 4L)[[kind]]
  n <- length(xyz$x)
  name <- c(points = "points3d", lines = "segments3d", triangles = "triangles3d",
            quads = "quads3d")[[kind]]
  parts <- split_primitive_attributes(list(...))
  if (length(parts$attributes)) {
    material <- do.call(material3d_call, c(parts$material, list(width = width)))
    if (n == 0L) return(invisible(integer(0)))
    return(invisible(add_with_attributes(kind, name, xyz, parts$attributes, material)))
  }
  if (n %% per != 0L) {
    stop(sprintf("%s needs a multiple of %d vertices, but 'x', 'y' and 'z' have %d",
                 name, per, n), call. = FALSE)
  }
  material <- material3d_call(..., width = width)
  if (n == 0L) return(invisible(integer(0)))
  invisible(vtk_call(rglvtk_shape_add, kind, xyz$x, xyz$y, xyz$z, material$color,
                     material$alpha, material))
}

#' Spheres and sprites, the rgl 1.x way
#'
#' `spheres3d()` draws spheres of the given radii around `x, y, z`, as
#' [rgl.spheres()] does; `sprites3d()` squares facing the viewer, as
#' [rgl.sprites()] (`radius` is their side, as in rgl). Both start from the
#' persistent material of [material3d()].
#'
#' @inheritParams primitives3d
#' @param ... Material arguments, see [material3d()].
#' @param radius Radii (sides, for sprites), recycled; finite and >= 0.
#' @param fastTransparency rgl's choice of drawing for translucent spheres;
#'   rglvtk sorts translucency itself, so it is only checked.
#' @param shapes `NULL` for squares; or ids of shapes in the current
#'   subscene (as [shade3d()] or [ids3d()] return them) for rgl's 3D sprites:
#'   the shapes are taken off the scene and drawn at every sprite centre, the
#'   shapes' origin at the centre, scaled by `radius` (the shapes' coordinates
#'   times `radius` data units). `shapes` is evaluated with
#'   `par3d(ignoreExtent = TRUE)`, as in rgl, so drawing the shapes in the call
#'   leaves the scene's bounds alone. Points, lines, triangles, quads, meshes,
#'   spheres and surfaces can be sprites; text and other sprites cannot.
#' @param userMatrix For 3D sprites: the 4 x 4 transformation of the shapes'
#'   coordinates; by default `r3dDefaults$userMatrix`. As rgl 1.0.1 does, the
#'   shapes are transformed by its transpose (for a rotation, the opposite
#'   turn), so that rgl's pictures and rglvtk's agree.
#' @param fixedSize `TRUE` draws the sprites at a fixed size on the screen,
#'   not shrinking with distance or zoom, as rgl: squares 27 times `radius`
#'   pixels a side, 3D sprites 27 pixels per unit of the shapes' coordinates
#'   times `radius`. With `rotating = TRUE` (squares in the data's x-y plane,
#'   turning with the scene) the size follows the zoom and the window as in
#'   rgl instead: a side of `216 * radius * zoom / sqrt(width * height)` data
#'   units for squares.
#' @param rotating `TRUE` turns the squares (in the data's x-y plane) or the
#'   copies with the scene. For 3D sprites: `FALSE` (the default) keeps every copy at
#'   the orientation `userMatrix` gives it however the scene turns (the
#'   copies are placed in eye coordinates, at each centre's position); `TRUE`
#'   turns them with the scene.
#' @param adj,pos,offset As [text3d()]'s: `adj` (1 to 3 numbers, each 0.5
#'   if missing) moves each square or copy along the screen's x, y and z by
#'   `(1 - 2 adj)` halves of its size (0.5: centred, 0: to the right of the
#'   point, 1: to the left); `pos` (0 to 6, recycled; overrides `adj`) puts it
#'   centred, below, left of, above, right of, in front of or behind its
#'   point, `offset` (a fraction of its size) away.
#' @section 3D sprites:
#' Every copy of a shape is drawn in that shape's own material, so 3D
#' sprites take their colours from the shapes, not from `...`. rglvtk draws
#' all copies of a shape as one mesh, placed again on the CPU when the
#' camera moves (1e3 sprites of a mesh of a few hundred vertices: a few
#' milliseconds per view). Exports ([writeOBJ()] and the others) leave 3D
#' sprites out.
#' @return The id of the new shape, invisibly.
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' spheres3d(rnorm(10), rnorm(10), rnorm(10), radius = runif(10, 0.1, 0.3),
#'           color = rainbow(10))
#' sprites3d(0, 0, 2, radius = 0.5, color = "grey50", lit = FALSE)
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' # 3D sprites: a red tetrahedron at each of 10 points, facing the viewer
#' # the same way however the scene turns
#' open3d(windowRect = c(0, 0, 256, 256))
#' sprites3d(rnorm(10), rnorm(10), rnorm(10), radius = 0.5,
#'           shapes = shade3d(tetrahedron3d(), col = "red"))
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @name spheres3d
NULL

#' @rdname spheres3d
#' @export
spheres3d <- function(x, y = NULL, z = NULL, radius = 1, fastTransparency = TRUE, ...) {
  xyz <- check_xyz(x, y, z, recycle = TRUE)
  radius <- check_radius(radius)
  check_flag(fastTransparency, "fastTransparency")
  material <- material3d_call(...)
  invisible(vtk_call(rglvtk_spheres_add, xyz$x, xyz$y, xyz$z, radius, material$color,
                     material$alpha, material))
}

#' @rdname spheres3d
#' @export
sprites3d <- function(x, y = NULL, z = NULL, radius = 1, shapes = NULL, userMatrix,
                      fixedSize = FALSE, adj = 0.5, pos = NULL, offset = 0.25,
                      rotating = FALSE, ...) {
  check_flag(fixedSize, "fixedSize")
  check_flag(rotating, "rotating")
  if (missing(userMatrix)) {
    userMatrix <- getr3dDefaults("userMatrix")
    if (is.null(userMatrix)) userMatrix <- diag(4)
  }
  if (!is.numeric(userMatrix) || !identical(dim(userMatrix), c(4L, 4L)) ||
      any(!is.finite(userMatrix))) {
    stop_arg("userMatrix", "must be a 4 x 4 matrix of finite numbers")
  }
  if (!is.numeric(adj) || !length(adj) %in% 1:3 || any(!is.finite(adj))) {
    stop_arg("adj", "must be 1 to 3 finite numbers")
  }
  if (!is.null(pos) && (!is.numeric(pos) || !length(pos) || anyNA(pos) ||
                        any(pos != round(pos)) || any(pos < 0 | pos > 6))) {
    stop_arg("pos", paste("must be integers from 0 to 6 (centred, below, left, above, right,",
                          "in front, behind)"))
  }
  offset <- check_number(offset, "offset")
  material <- material3d_call(...)
  if (!missing(shapes)) {
    # As rgl: `shapes` (often the call that draws them) is evaluated with the
    # extent ignored, so that the shapes leave the scene's bounds as they were.
    old <- par3d(ignoreExtent = TRUE)
    shapes <- tryCatch(shapes, finally = par3d(old))
  }
  adj <- as.double(c(adj, 0.5, 0.5, 0.5)[1:3])
  pos <- as.integer(if (is.null(pos)) integer() else pos)
  if (is.null(shapes)) {
    xyz <- check_xyz(x, y, z, recycle = TRUE)
    radius <- check_radius(radius)
    return(invisible(vtk_call(rglvtk_sprites_add, xyz$x, xyz$y, xyz$z, radius, material$color,
                              material$alpha, material, adj, pos, offset, rotating,
                              fixedSize)))
  }
  if (!is.numeric(shapes) || !length(shapes) || anyNA(shapes) || any(shapes != round(shapes))) {
    stop_arg("shapes", "must be ids of shapes in the scene (as shade3d() or ids3d() return them)")
  }
  xyz <- check_xyz(x, y, z, recycle = TRUE)
  radius <- check_radius(radius)
  # rgl 1.0.1 hands the matrix to its C code row by row, which reads it as
  # columns: it turns the shapes by the transpose of `userMatrix` (the inverse
  # of a rotation). Its pictures are the reference, so the same is done here.
  invisible(vtk_call(rglvtk_shape_sprites_add, xyz$x, xyz$y, xyz$z, radius, as.integer(shapes),
                     t(userMatrix), fixedSize, rotating, adj, pos, offset, material))
}

#' Text, the rgl 1.x way
#'
#' rgl 1.x's `text3d()` (also spelled `texts3d()`): labels that face the
#' viewer, anchored at `x, y, z`, in the colour of the persistent material
#' ([material3d()]: black after [open3d()]). `adj` places the text as rgl
#' places FreeType text: 0 starts it at the anchor, 1 ends it there; a
#' second value moves its baseline down by that fraction of the font's
#' ascender (0: the baseline at the anchor, 0.5: the anchor half way up the
#' capitals, 1: the anchor at the top of the line). `pos` puts it below (1),
#' left of (2), above (3) or right of (4) the anchor, `offset` away (in
#' ascenders vertically, in widths of an "m" horizontally, as rgl); `pos =
#' 0` centres it. `cex` scales the 16-pixel font; `family` (`"sans"`,
#' `"serif"`, `"mono"`) and `font` (1 plain, 2 bold, 3 italic, 4 bold italic)
#' pick a DejaVu font (`options(rglvtk.font = path)` overrides both).
#' Labels with different fonts or positions become one shape each.
#'
#' With the material's `margin` set to an edge name (`text3d(..., margin =
#' "x++", floating = TRUE)`, or by [material3d()]), the coordinates are rgl's
#' margin coordinates `at`, `line` and `level` against that edge, and the
#' labels are placed for every view as [mtext3d()]'s are (that needs a
#' [bbox3d()] decoration).
#'
#' @inheritParams primitives3d
#' @param ... Material arguments, see [material3d()].
#' @param texts The labels, recycled to the anchors.
#' @param adj One or two adjustments, see Description; a third (rgl's depth
#'   adjustment) is ignored.
#' @param pos `NULL`, or positions 0 to 4 (recycled), see Description.
#' @param offset Distance of `pos` placement: in the font's ascenders
#'   (above, below) or widths of an "m" (left, right).
#' @param usePlotmath Plotmath expressions are not supported: must be
#'   `FALSE` (character labels).
#' @param family,font,cex The font; by default [par3d()]'s.
#' @param useFreeType Ignored: rglvtk always uses FreeType (VTK's).
#' @return The id of the new shape (ids, with several fonts or positions),
#'   invisibly.
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' points3d(1:3, 1:3, 1:3, size = 6, color = "red")
#' text3d(1:3, 1:3, 1:3, c("one", "two", "three"), pos = 3, cex = 1.2)
#' text3d(2, 1, 1, "bold", font = 2, color = "blue")
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @export
text3d <- function(x, y = NULL, z = NULL, texts, adj = 0.5, pos = NULL, offset = 0.5,
                   usePlotmath = is.language(texts), family = par3d("family"),
                   font = par3d("font"), cex = par3d("cex"), useFreeType = par3d("useFreeType"),
                   ...) {
  if (missing(texts)) stop_arg("texts", "must hold at least one label")
  if (!identical(usePlotmath, FALSE)) {
    stop_arg("usePlotmath", "is not supported: give character labels")
  }
  xyz <- check_xyz(x, y, z, recycle = TRUE)
  n <- length(xyz$x)
  # Before the labels are copied and split by font (see rgl.texts()).
  check_mesh_memory(n, 2200, "labels ('x', 'y', 'z')")
  texts <- check_labels(texts, "texts")
  if (!length(texts)) {
    if (n) warning("No text to plot", call. = FALSE)
    return(invisible(integer(0)))
  }
  if (!is.numeric(adj) || !length(adj) || anyNA(adj) || any(!is.finite(adj))) {
    stop_arg("adj", "must be one to three finite numbers")
  }
  adj <- c(adj, 0.5, 0.5)[1:2]
  offset <- check_number(offset, "offset")
  if (!is.null(pos)) {
    if (!is.numeric(pos) || !length(pos) || anyNA(pos) || any(!pos %in% 0:6)) {
      stop_arg("pos", "must be positions 0 to 4 (0 centred, 1 below, 2 left, 3 above, 4 right)")
    }
  }
  if (!is.character(family) || !length(family) || anyNA(family)) {
    stop_arg("family", "must be font family names")
  }
  font <- check_fonts(font)
  if (!is.numeric(cex) || !length(cex) || any(!is.finite(cex)) || any(cex <= 0)) {
    stop_arg("cex", "must be numbers > 0")
  }
  check_flag(isTRUE(useFreeType) || isFALSE(useFreeType), "useFreeType")
  merged <- material3d_merged(...)
  material <- material_for(merged, "size")
  # rgl 1.x's margin text: the coordinates are at, line and level.
  margin <- if (nzchar(merged$margin)) parse_edge(merged$margin, "margin",
                                                  floating = isTRUE(merged$floating))
  if (!is.null(margin)) check_margin_coords(xyz)
  if (n == 0L) return(invisible(integer(0)))
  texts <- rep_len(texts, n)
  nfonts <- max(length(family), length(font), length(cex))
  label_font <- rep_len(seq_len(nfonts), n)
  label_pos <- if (is.null(pos)) rep(-1L, n) else rep_len(as.integer(pos), n)
  groups <- interaction(label_font, label_pos, drop = TRUE, lex.order = TRUE)
  colour_of <- rep_len(seq_len(ncol(material$color)), n)
  alpha_of <- rep_len(seq_along(material$alpha), n)
  ids <- integer()
  for (g in levels(groups)) {
    i <- which(groups == g)
    k <- label_font[i[1]]
    p <- label_pos[i[1]]
    a <- if (p < 0) adj else pos_adj(p, offset, texts[i])
    size <- max(4L, min(512L, as.integer(round(16 * rep_len(cex, nfonts)[k]))))
    file <- font_file_for(rep_len(family, nfonts)[k], rep_len(font, nfonts)[k])
    colour <- material$color[, colour_of[i], drop = FALSE]
    ids <- c(ids, if (is.null(margin)) {
      vtk_call(rglvtk_texts_add, xyz$x[i], xyz$y[i], xyz$z[i], texts[i], a, colour,
               material$alpha[alpha_of[i]], material, file, size)
    } else {
      vtk_call(rglvtk_margin_texts_add, margin$coord, as.integer(margin$signs),
               isTRUE(merged$floating), xyz$x[i], xyz$y[i], xyz$z[i], texts[i], a, colour,
               material$alpha[alpha_of[i]], material, file, size)
    })
  }
  invisible(ids)
}

# Margin coordinates: `at` any number (NA the middle, -Inf and Inf the
# ends), `line` and `level` finite.
check_margin_coords <- function(xyz) {
  if (any(!is.finite(xyz$y))) stop_arg("y", "(the margin line) must be finite with 'margin'")
  if (any(!is.finite(xyz$z))) stop_arg("z", "(the margin level) must be finite with 'margin'")
  invisible(xyz)
}

#' @rdname text3d
#' @export
# rgl's texts3d() is text3d() itself, with its arguments (`texts`; `text`
# matches it partially).
texts3d <- text3d

# rgl's pos as an adjustment (x, y, and a shift in widths of an "m"):
# below and above, `offset` ascenders from the anchor; left and right,
# `offset` widths of an "m" (as rgl's FreeType labels).
pos_adj <- function(pos, offset, texts) {
  switch(as.character(pos),
    "1" = c(0.5, 1 + offset, 0),
    "2" = c(1, 0.5, -offset),
    "3" = c(0.5, -offset, 0),
    "4" = c(0, 0.5, offset),
    c(0.5, 0.5, 0))
}

# The TrueType file for rgl's family and font: DejaVu Sans, Serif and Sans
# Mono, plain, bold, italic (oblique) and bold italic; options(rglvtk.font)
# wins, and without DejaVu the default font.
font_file_for <- function(family = "sans", font = 1L) {
  chosen <- getOption("rglvtk.font")
  if (is.character(chosen) && length(chosen) == 1L && file.exists(chosen)) return(chosen)
  base <- switch(tolower(family), serif = "DejaVuSerif", mono = "DejaVuSansMono", "DejaVuSans")
  italic <- if (base == "DejaVuSerif") "Italic" else "Oblique"
  style <- switch(as.character(font), "2" = "-Bold", "3" = paste0("-", italic),
                  "4" = paste0("-Bold", italic), "")
  dirs <- c("/usr/share/fonts/truetype/dejavu", "/usr/share/fonts/TTF", "/usr/share/fonts/dejavu",
            "/usr/local/share/fonts")
  candidates <- file.path(dirs, paste0(base, style, ".ttf"))
  hit <- candidates[file.exists(candidates)]
  if (length(hit)) hit[1] else font_file()
}

#' Surfaces, the rgl 1.x way
#'
#' rgl 1.x's `surface3d(x, y, z)`: the surface over the grid `x` by `y` with
#' heights `z` -- rgl's z-up convention, where [rgl.surface()] takes `(x, z,
#' y)` with y up: `surface3d(x, y, z)` draws what `rgl.surface(x, y, z)`
#' would with its second and third axes swapped, so the surface stands up
#' in z and the default view of [open3d()] shows it from above the x-y
#' plane. `terrain3d()` is the same function under rgl's other name. The
#' persistent material ([material3d()]) applies, with `color` and `alpha`
#' recycled over the grid nodes.
#'
#' @param x,y Grid vectors (at least 2 values each), increasing or
#'   decreasing; or, as in rgl, matrices of the nodes' x and y (a parametric
#'   surface through the nodes, `z` a matrix of the same size; a vector
#'   stands for a matrix whose rows (x) or columns (y) it runs along).
#' @param z A `length(x)` by `length(y)` matrix of heights (or a vector of
#'   that many, column by column).
#' @param ... Material arguments, see [material3d()].
#' @param normal_x,normal_y,normal_z Normals at the nodes (matrices or
#'   vectors, one value per node), all three or none; by default each node's
#'   normal is the mean of its quads'.
#' @param texture_s,texture_t Texture coordinates at the nodes, both or
#'   neither; by default the texture spans the grid once.
#' @param flip `FALSE`: the surface's front faces up (towards +z for a
#'   height grid), whichever way the grid runs; `TRUE`: its front faces
#'   down, so the material's `front` and `back` styles (and culling) trade
#'   sides, as rgl's `flip` does.
#' @return The id of the new shape, invisibly.
#' @examples
#' # R's volcano, its relief doubled, on a 10 m grid, coloured by height; the device is
#' # left open, so that other pages' examples (observer3d's) can start from it.
#' z <- 2 * datasets::volcano
#' x <- 10 * seq_len(nrow(z))
#' y <- 10 * seq_len(ncol(z))
#' heights <- z - min(z) + 1
#' palette <- grDevices::terrain.colors(max(heights))
#' open3d()
#' surface3d(x, y, z, color = palette[heights], back = "lines")
#' @export
surface3d <- function(x, y = NULL, z = NULL, ..., normal_x = NULL, normal_y = NULL,
                      normal_z = NULL, texture_s = NULL, texture_t = NULL, flip = FALSE) {
  flip <- check_flag(flip, "flip")
  if (!is.numeric(z) && !(is.logical(z) && length(z) && all(is.na(z)))) {
    stop_arg("z", "must be numeric heights")
  }
  parametric <- is.matrix(x) || is.matrix(y)
  if (parametric) {
    if (!is.matrix(z) || any(dim(z) < 2L)) {
      stop_arg("z", "must be a matrix of at least 2 x 2 nodes when 'x' or 'y' is a matrix")
    }
    nx <- nrow(z)
    ny <- ncol(z)
    x <- surface_nodes(x, "x", nx, ny, along = 1L)
    y <- surface_nodes(y, "y", nx, ny, along = 2L)
  } else {
    for (arg in list(list(x, "x"), list(y, "y"))) {
      if (!is.numeric(arg[[1]]) || length(arg[[1]]) < 2L) {
        stop_arg(arg[[2]], "must be a numeric vector of at least 2 grid values, or a matrix")
      }
    }
    nx <- length(x)
    ny <- length(y)
    fits <- if (is.matrix(z)) identical(as.integer(dim(z)), c(nx, ny)) else length(z) == nx * ny
    if (!fits) {
      stop_arg("z", sprintf("must be a %d x %d matrix (length(x) x length(y)), not %s", nx, ny,
                            paste(if (is.matrix(z)) dim(z) else length(z), collapse = " x ")))
    }
  }
  given <- surface_given(list(normal_x = normal_x, normal_y = normal_y, normal_z = normal_z,
                              texture_s = texture_s, texture_t = texture_t), nx * ny)
  material <- material3d_call(...)
  if (flip) {
    # Which side is the front shows only in the front/back styles (lighting is
    # two-sided), so trading them draws what turning every face over would.
    material[c("front", "back")] <- material[c("back", "front")]
  }
  if (parametric) {
    return(invisible(vtk_call(rglvtk_surface_nodes_add, as.double(x), as.double(y),
                              as.double(z), nx, ny, material$color, material$alpha, material,
                              given)))
  }
  # The model's grid over x and its second axis (here y), heights along z.
  invisible(vtk_call(rglvtk_surface_add, as.double(x), as.double(y), as.double(z),
                     material$color, material$alpha, material, TRUE, given))
}

# x or y of a parametric surface as an nx x ny matrix: the matrix itself, or a
# vector along its rows (x, length nx) or columns (y, length ny), as rgl takes them.
surface_nodes <- function(v, name, nx, ny, along) {
  if (!is.numeric(v) && !(is.logical(v) && length(v) && all(is.na(v)))) {
    stop_arg(name, "must be numeric")
  }
  if (is.matrix(v)) {
    if (!identical(as.integer(dim(v)), c(nx, ny))) {
      stop_arg(name, sprintf("must be a %d x %d matrix, as 'z' is, not %s", nx, ny,
                             paste(dim(v), collapse = " x ")))
    }
    return(v)
  }
  n <- if (along == 1L) nx else ny
  if (length(v) != n) {
    stop_arg(name, sprintf("must be a %d x %d matrix or a vector of %d values", nx, ny, n))
  }
  if (along == 1L) matrix(v, nx, ny) else matrix(v, nx, ny, byrow = TRUE)
}

# surface3d()'s normals and texture coordinates, checked: all three normals or
# none, both texture coordinates or none, one finite number (or NA) per node.
surface_given <- function(given, n) {
  groups <- list(c("normal_x", "normal_y", "normal_z"), c("texture_s", "texture_t"))
  for (group in groups) {
    have <- !vapply(given[group], is.null, logical(1))
    if (any(have) && !all(have)) {
      stop_arg(group[!have][1], sprintf("must be given with '%s'",
                                        paste(group[have], collapse = "', '")))
    }
  }
  for (name in names(given)) {
    v <- given[[name]]
    if (is.null(v)) next
    if (!is.numeric(v) || length(v) != n) {
      stop_arg(name, sprintf("must hold one number per node (%d), not %d", n, length(v)))
    }
    given[[name]] <- as.double(v)
  }
  given
}

#' @rdname surface3d
#' @export
terrain3d <- surface3d

#' Lines and planes through the scene, and clip planes, the rgl 1.x way
#'
#' rgl 1.x's `abclines3d()`, `planes3d()` and `clipplanes3d()`: the lines
#' through `x, y, z` along `a, b, c`, the planes `a x + b y + c z + d = 0`,
#' drawn where they cross the bounding box of the other shapes, and clip
#' planes that keep what lies where `a x + b y + c z + d >= 0`, as
#' [rgl.abclines()], [rgl.planes()] and [rgl.clipplanes()] draw them. Lines
#' and planes start from the persistent material ([material3d()]); lines are
#' `lwd` pixels wide.
#'
#' @inheritParams rgl.planes
#' @return The id of the new object, invisibly.
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' x <- rnorm(100)
#' y <- rnorm(100)
#' z <- 0.2 * x - 0.3 * y + rnorm(100, sd = 0.3)
#' spheres3d(x, y, z, radius = 0.1, color = "red")
#' abclines3d(0, 0, 0, a = diag(3), color = "grey40")
#' fit <- coef(lm(z ~ x + y))
#' planes3d(fit[["x"]], fit[["y"]], -1, fit[["(Intercept)"]], alpha = 0.5, color = "steelblue")
#' clipplanes3d(1, 0, 0, 0)
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @name planes3d
NULL

#' @rdname planes3d
#' @export
abclines3d <- function(x, y = NULL, z = NULL, a, b = NULL, c = NULL, ...) {
  add_abclines(x, y, z, a, b, c, function() material3d_call(..., width = "lwd"))
}

#' @rdname planes3d
#' @export
planes3d <- function(a, b = NULL, c = NULL, d = 0, ...) {
  normal <- check_plane_args(a, b, c, d)
  material <- material3d_call(...)
  invisible(vtk_call(rglvtk_planes_add, normal$x, normal$y, normal$z, normal$d,
                     material$color, material$alpha, material))
}

#' @rdname planes3d
#' @export
clipplanes3d <- function(a, b = NULL, c = NULL, d = 0) {
  normal <- check_plane_args(a, b, c, d)
  ensure_device3d()
  invisible(vtk_call(rglvtk_clipplanes_add, normal$x, normal$y, normal$z, normal$d))
}
