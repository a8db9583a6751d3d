#' Draw mesh objects
#'
#' `shade3d()` draws a mesh's faces filled, `wire3d()` their edges and
#' `dot3d()` their vertices (the faces' front and back drawn as `"lines"` or
#' `"points"`), as rgl does; points (`ip`) and segments (`is`) of the mesh
#' are drawn as they are. The material is the mesh's own (`x$material`) with
#' the arguments in `...` over it (`override = TRUE`) or under it (`override
#' = FALSE`), on top of the persistent material of [material3d()]. Without
#' normals a mesh is lit face by face (faceted); [addNormals()] gives it
#' normals that make it smooth.
#'
#' `meshColor` says how a vector of colours (and alphas) applies:
#' `"vertices"` one per vertex, in the order of the columns of `x$vb`;
#' `"faces"` one per triangle, then (starting again) one per quad;
#' `"legacy"` one per corner of the faces, in the order the index matrices
#' list them (rgl before 0.100.1); `"edges"` (only when both sides are drawn
#' as lines) one per edge, the three of each triangle then the four of each
#' quad. A mesh's own `meshColor` is used unless the argument is given.
#'
#' The faces are drawn over the mesh's shared vertices: the vertices are
#' copied once, into the drawn geometry, and the faces become an index list,
#' so a mesh of millions of triangles draws without expanding them in R.
#' Only per-face or per-corner colours that differ give each face corner a
#' vertex of its own.
#'
#' @param x A `mesh3d` or `shapelist3d` object.
#' @param override Whether the material arguments in `...` take precedence
#'   over the mesh's own material.
#' @param meshColor How colours apply, see Details.
#' @param texcoords Texture coordinates, an n x 2 matrix (one row per
#'   vertex), instead of the mesh's own.
#' @param ... Material properties (other arguments are ignored, as in rgl).
#' @param front,back How the two sides of the faces are drawn: `"filled"`,
#'   `"lines"`, `"points"` or `"culled"`.
#' @return The ids of the shapes drawn, invisibly, named by kind
#'   (`triangles`, `quads`, `segments`, `points`).
#' @seealso [mesh3d()], [plot3d.mesh3d()], [shapelist3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' wire3d(mesh3d(vertices = c(-1, -1, 0,  1, -1, 0,  1, 1, 0,  -1, 1, 0), quads = 1:4))
#' shade3d(translate3d(cuboctahedron3d(), 3, 0, 0),
#'         col = rainbow(14), meshColor = "faces")
#' dot3d(translate3d(icosahedron3d(), -3, 0, 0), size = 5, color = "red")
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @export
shade3d <- function(x, ...) UseMethod("shade3d")

#' @rdname shade3d
#' @export
wire3d <- function(x, ...) UseMethod("wire3d")

#' @rdname shade3d
#' @export
dot3d <- function(x, ...) UseMethod("dot3d")

#' @rdname shade3d
#' @export
shade3d.mesh3d <- function(x, override = TRUE,
                           meshColor = c("vertices", "edges", "faces", "legacy"),
                           texcoords = NULL, ..., front = "filled", back = "filled") {
  if (missing(front) && !is.null(x$material$front)) front <- x$material$front
  if (missing(back) && !is.null(x$material$back)) back <- x$material$back
  draw_mesh3d(x, override, meshColor, missing(meshColor), texcoords, front, back, list(...))
}

#' @rdname shade3d
#' @export
wire3d.mesh3d <- function(x, ..., front = "lines", back = "lines") {
  if (missing(front) && !is.null(x$material$front)) front <- x$material$front
  if (missing(back) && !is.null(x$material$back)) back <- x$material$back
  shade3d.mesh3d(x, ..., front = front, back = back)
}

#' @rdname shade3d
#' @export
dot3d.mesh3d <- function(x, ..., front = "points", back = "points") {
  if (missing(front) && !is.null(x$material$front)) front <- x$material$front
  if (missing(back) && !is.null(x$material$back)) back <- x$material$back
  shade3d.mesh3d(x, ..., front = front, back = back)
}

#' @rdname shade3d
#' @export
shade3d.shapelist3d <- function(x, override = TRUE, ...) {
  draw_shapelist(x, function(item) shade3d(item, override = override, ...))
}

#' @rdname shade3d
#' @export
wire3d.shapelist3d <- function(x, override = TRUE, ...) {
  draw_shapelist(x, function(item) wire3d(item, override = override, ...))
}

#' @rdname shade3d
#' @export
dot3d.shapelist3d <- function(x, override = TRUE, ...) {
  draw_shapelist(x, function(item) dot3d(item, override = override, ...))
}

# Draws every item; if one fails, the ones drawn before it go again.
draw_shapelist <- function(x, draw) {
  for (item in x) {
    if (!inherits(item, "shape3d")) stop_arg("x", "must hold only shape3d objects (meshes)")
  }
  ids <- integer()
  ok <- FALSE
  on.exit(if (!ok) undraw(ids))
  for (item in x) ids <- c(ids, draw(item))
  ok <- TRUE
  invisible(ids)
}

undraw <- function(ids) {
  for (id in ids) try(vtk_call(rglvtk_pop_id, id), silent = TRUE)
}

# The names material3d() knows.
mesh_material_names <- function() {
  c("col", setdiff(names(material3d_defaults()), "isTransparent"))
}

keep_material <- function(m) {
  if (!length(m)) return(list())
  nms <- names(m)
  if (is.null(nms)) return(list())
  m <- m[nzchar(nms) & nms %in% mesh_material_names()]
  names(m)[names(m) == "col"] <- "color"
  m[!duplicated(names(m), fromLast = TRUE)]
}

draw_mesh3d <- function(x, override, meshColor, default_color, texcoords, front, back, args) {
  check_mesh(x)
  check_flag(override, "override")
  front <- check_face_style(front, "front")
  back <- check_face_style(back, "back")
  styles <- c(fill = "filled", line = "lines", point = "points", cull = "culled")
  call_material <- c(list(front = styles[[front]], back = styles[[back]]), keep_material(args))
  own <- keep_material(x$material)
  if (override) {
    material <- own
    material[names(call_material)] <- call_material
    if (!default_color || is.null(x$meshColor)) meshColor <- check_mesh_color(meshColor)
    else meshColor <- check_mesh_color(x$meshColor)
    if (is.null(texcoords) && !is.null(x$texcoords)) texcoords <- t(x$texcoords)
  } else {
    material <- call_material
    material[names(own)] <- own
    meshColor <- check_mesh_color(if (is.null(x$meshColor)) meshColor else x$meshColor)
    if (!is.null(x$texcoords)) texcoords <- t(x$texcoords)
  }
  if (meshColor == "edges" && !(front == "line" && back == "line")) {
    stop_arg("meshColor", "= \"edges\" needs both sides drawn as lines (front = back = \"lines\")")
  }
  if (meshColor == "faces" && (length(x$ip) || length(x$is))) {
    stop_arg("meshColor", "= \"faces\" cannot colour a mesh with points or segments")
  }
  vb <- x$vb
  if (nrow(vb) == 3L) vb <- rbind(vb, 1)
  storage.mode(vb) <- "double"
  n <- ncol(vb)
  for (part in c("ip", "is", "it", "ib")) {
    idx <- x[[part]]
    if (!length(idx)) next
    # range() in one pass, without vectors of the index's length.
    r <- if (is.numeric(idx)) suppressWarnings(range(idx)) else c(NA, NA)
    if (anyNA(r) || r[1] < 1 || r[2] > n) {
      stop_arg("x", sprintf("has vertex numbers in '%s' outside 1 to %d", part, n))
    }
  }
  if (!is.null(texcoords)) {
    texcoords <- as.matrix(texcoords)
    if (!is.numeric(texcoords) || ncol(texcoords) != 2L || nrow(texcoords) != n) {
      stop_arg("texcoords", sprintf("must be a %d x 2 matrix (a row per vertex)", n))
    }
    texcoords <- t(texcoords)
    storage.mode(texcoords) <- "double"
  }
  normals <- x$normals
  if (!is.null(normals)) {
    if (!is.numeric(normals) || !is.matrix(normals) || !nrow(normals) %in% 3:4 ||
        ncol(normals) != n) {
      stop_arg("x", sprintf("has 'normals' that are not 3 or 4 x %d", n))
    }
    storage.mode(normals) <- "double"
  }
  # Every check (and the texture file) before the first shape is drawn.
  faces_material <- do.call(material3d_call, c(material, list(width = "faces")))
  segs_material <- do.call(material3d_call, c(material, list(width = "lwd")))
  pts_material <- do.call(material3d_call, c(material, list(width = "size")))

  ids <- integer()
  ok <- FALSE
  on.exit(if (!ok) undraw(ids))
  # Euclidean vertices only for what is drawn vertex by vertex (points,
  # segments, edges); faces go to C++ with the homogeneous vb as it is.
  expanded <- function(kind, idx, m, mode) {
    idx <- as.vector(idx)
    xyz <- vb[1:3, idx, drop = FALSE] / rep(vb[4, idx], each = 3)
    cols <- spread_colors(m, idx, mode, n)
    vtk_call(rglvtk_shape_add, kind, xyz[1, ], xyz[2, ], xyz[3, ], cols$color,
             cols$alpha, m)
  }
  if (length(x$ip)) ids <- c(ids, points = expanded("points", x$ip, pts_material, meshColor))
  if (length(x$is)) ids <- c(ids, segments = expanded("lines", x$is, segs_material, meshColor))
  for (part in c("it", "ib")) {
    idx <- x[[part]]
    if (!length(idx)) next
    per <- if (part == "it") 3L else 4L
    if (!is.matrix(idx) || nrow(idx) != per) idx <- matrix(idx, nrow = per)
    kind <- if (part == "it") "triangles" else "quads"
    if (meshColor == "edges") {
      edges <- idx[as.vector(rbind(seq_len(per), c(2:per, 1L))), , drop = FALSE]
      ids <- c(ids, stats::setNames(expanded("lines", edges, segs_material, "edges"), kind))
      next
    }
    mode <- switch(meshColor, vertices = "vertices", faces = "faces", legacy = "corners")
    if (!is.integer(idx)) storage.mode(idx) <- "integer"
    ids <- c(ids, stats::setNames(vtk_call(rglvtk_mesh_add, kind, vb, idx, normals, texcoords,
                                           mode, faces_material$color, faces_material$alpha,
                                           faces_material), kind))
  }
  ok <- TRUE
  invisible(ids)
}

# Colours and alphas of the vertices `idx` drawn one by one (points,
# segments, edges), recycled as rgl's meshColor says.
spread_colors <- function(m, idx, mode, n) {
  pick <- function(k) {
    switch(mode,
      vertices = rep_len(seq_len(k), max(n, 1L))[idx],
      # An edge's colour on both its ends.
      edges = rep(rep_len(seq_len(k), length(idx) / 2), each = 2),
      rep_len(seq_len(k), length(idx)))
  }
  list(color = m$color[, pick(ncol(m$color)), drop = FALSE], alpha = m$alpha[pick(length(m$alpha))])
}

#' Plot a mesh
#'
#' `plot3d()` for a `mesh3d` object: draws it with [shade3d()], [wire3d()]
#' or [dot3d()] (`type`) on a fresh scene (unless `add = TRUE`) and, when
#' the decorations are there, with axes, box and labels (`xlab`, `ylab`,
#' `zlab`, or the mesh's own `x$xlab` ...) in the aspect ratio `aspect`.
#'
#' @param x A `mesh3d` object.
#' @param xlab,ylab,zlab Axis labels.
#' @param type `"shade"`, `"wire"` or `"dots"`.
#' @param add Add to the current scene instead of starting a new one.
#' @param aspect Passed to `decorate3d()`.
#' @param ... Material properties for the mesh, and decoration arguments
#'   (`decorate = FALSE` leaves out axes and box).
#' @return The ids drawn, invisibly.
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' plot3d(addNormals(subdivision3d(icosahedron3d(), 2)), col = "orange")
#' close3d()
#' @export
plot3d.mesh3d <- function(x, xlab = "x", ylab = "y", zlab = "z",
                          type = c("shade", "wire", "dots"), add = FALSE, aspect = !add, ...) {
  check_mesh(x)
  type <- if (identical(type, c("shade", "wire", "dots"))) "shade" else
    check_choice(type, "type", c("shade", "wire", "dots"))
  check_flag(add, "add")
  args <- list(...)
  decorate <- if (is.null(args$decorate)) TRUE else check_flag(args$decorate, "decorate")
  args$decorate <- NULL
  if (missing(xlab) && !is.null(x$xlab)) xlab <- x$xlab
  if (missing(ylab) && !is.null(x$ylab)) ylab <- x$ylab
  if (missing(zlab) && !is.null(x$zlab)) zlab <- x$zlab
  ns <- asNamespace("rglvtk")
  if (!add) {
    ensure_device3d()
    next_scene <- get0("next3d", envir = ns, inherits = FALSE)
    if (is.function(next_scene)) next_scene() else clear3d()
  }
  draw <- switch(type, shade = shade3d, wire = wire3d, dots = dot3d)
  ids <- do.call(draw, c(list(x), args))
  decorate_fn <- get0("decorate3d", envir = ns, inherits = FALSE)
  if (!add && decorate && is.function(decorate_fn)) {
    ids <- c(ids, do.call(decorate_fn, c(list(xlab = xlab, ylab = ylab, zlab = zlab,
                                              aspect = aspect), args)))
  }
  invisible(ids)
}

#' Lists of shapes
#'
#' `shapelist3d()` places copies of meshes: each is rotated by `matrix` (a
#' 4 x 4 matrix, or a list of them), scaled by `size` and moved to `x, y,
#' z`, with the material arguments in `...` (recycled, one value each) over
#' (`override = TRUE`) or under its own material; all of these are recycled
#' to the longest. The result, a list of class `c("shapelist3d",
#' "shape3d")`, is drawn (with [shade3d()]) unless `plot = FALSE`.
#'
#' @param shapes A `shape3d` object or a list of them.
#' @param x,y,z Where to put them.
#' @param size Their scale factors.
#' @param matrix `NULL`, or a transformation matrix or list of them.
#' @param override Whether `...` overrides each shape's material.
#' @param ... Material properties.
#' @param plot Whether to draw the list.
#' @return The `shapelist3d` object, invisibly.
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' shapelist3d(icosahedron3d(), x = rnorm(8), y = rnorm(8), z = rnorm(8),
#'             size = 0.2, col = rainbow(8))
#' close3d()
#' @export
shapelist3d <- function(shapes, x = 0, y = NULL, z = NULL, size = 1, matrix = NULL,
                        override = TRUE, ..., plot = TRUE) {
  if (inherits(shapes, "shape3d") && !inherits(shapes, "shapelist3d")) shapes <- list(shapes)
  if (!is.list(shapes) || !length(shapes) ||
      !all(vapply(shapes, inherits, logical(1), "shape3d"))) {
    stop_arg("shapes", "must be a shape3d object (a mesh) or a list of them")
  }
  # rgl hands x, y, z straight to xyz.coords(), which evaluates y, then z, then x:
  # so must we, or rgl's own example (x = rnorm(10), y = rnorm(10), ...) puts the
  # same random numbers on other axes.
  invisible(list(y, z, x))
  xyz <- check_xyz(x, y, z, recycle = TRUE)
  x <- xyz$x
  y <- if (length(xyz$y)) xyz$y else 0
  z <- if (length(xyz$z)) xyz$z else 0
  if (!is.numeric(size) || !length(size) || any(!is.finite(size))) {
    stop_arg("size", "must be finite numbers")
  }
  if (!is.logical(override) || !length(override) || anyNA(override)) {
    stop_arg("override", "must be TRUE or FALSE values")
  }
  check_flag(plot, "plot")
  if (!is.null(matrix)) {
    if (!is.list(matrix)) matrix <- list(matrix)
    matrix <- lapply(matrix, check_transform, name = "matrix", three = TRUE)
  }
  material <- list(...)
  if (length(material) && (is.null(names(material)) || any(!nzchar(names(material))))) {
    stop("material arguments must be named (e.g. color = \"red\")", call. = FALSE)
  }
  len <- max(length(matrix), length(x), length(y), length(z), length(shapes), length(size),
             length(override), lengths(material))
  pick <- function(v, i) v[[(i - 1L) %% length(v) + 1L]]
  out <- vector("list", len)
  for (i in seq_len(len)) {
    item <- pick(shapes, i)
    if (!is.null(matrix)) item <- rotate3d(item, matrix = pick(matrix, i))
    s <- pick(size, i)
    item <- translate3d(scale3d(item, s, s, s), pick(x, i), pick(y, i), pick(z, i))
    mine <- lapply(material, pick, i = i)
    if (!pick(override, i)) mine[names(item$material)] <- item$material
    item$material[names(mine)] <- mine
    out[[i]] <- item
  }
  class(out) <- c("shapelist3d", "shape3d")
  if (plot) shade3d(out)
  invisible(out)
}

#' @rdname addNormals
#' @export
addNormals.shapelist3d <- function(x, ...) {
  restructure_shapelist(x, lapply(x, addNormals, ...))
}

#' @rdname mesh3d
#' @param ... Unused by the print methods (as in rgl).
#' @export
print.shapelist3d <- function(x, prefix = "", ...) {
  cat(prefix, " shapelist3d object with ", length(x), " items:\n", sep = "")
  for (i in seq_along(x)) print(x[[i]], prefix = paste0(prefix, " [[", i, "]]"))
  invisible(x)
}
