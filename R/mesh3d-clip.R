#' Clip a mesh or drawn shapes to a region
#'
#' `clipMesh3d()` cuts away the part of a mesh where a function of the
#' vertices is on the wrong side of `bound`: it keeps `fn >= bound`
#' (`greater = TRUE`) or `fn <= bound`. The quads are split into triangles
#' first. A triangle with all three vertices kept stays, one with none goes;
#' a triangle crossed by the boundary is cut where `fn`, taken as linear
#' along each edge, equals `bound`: with one vertex kept it shrinks towards
#' it, with two it becomes a quadrilateral (two triangles). Segments are
#' shortened the same way, points kept or dropped. New vertices take
#' normals, texture coordinates and per-vertex colours interpolated along
#' their edge; colours per face stay with their faces (per corner,
#' `"legacy"`, become per face, from the first corner).
#'
#' `fn` can be a function, the name of one (`"x"`, `"y"` and `"z"` are the
#' coordinates), a numeric vector of one value per vertex, or `NULL` for the
#' values kept in `mesh$values`. A function with arguments `x`, `y` and `z`
#' receives the coordinates in them; any other receives an n x 3 matrix. It
#' must return one value per vertex. Because the cut is linear between
#' vertices, a curved boundary is approximated by the mesh's edges:
#' `minVertices` subdivides the mesh (by [subdivision3d()] without
#' deforming it) until it has at least that many vertices, for a closer
#' approximation.
#'
#' `clipObj3d()` does the same to shapes already drawn: it replaces each of
#' `ids` (triangles, quads, surfaces and other faced shapes, points,
#' segments and lines) by its clipped copy, drawn with the shape's own
#' material; `minVertices` halves the segments of lines too. A shape all of
#' whose vertices are kept is left as it is. rglvtk does not clip spheres, texts or sprites with it (rgl
#' keeps or drops them whole); such an id is an error, before anything is
#' changed.
#'
#' @param mesh A `mesh3d` object.
#' @param fn The function, its name, its values at the vertices, or `NULL`.
#' @param bound The value of `fn` on the boundary.
#' @param greater Whether to keep `fn >= bound` (`TRUE`) or `fn <= bound`.
#' @param minVertices Subdivide to at least this many vertices first.
#' @param plot Whether to draw the result with [shade3d()] (and return its
#'   ids) instead of returning it.
#' @param keepValues Whether the result keeps the values of `fn` at its
#'   vertices in `values` (when `plot = FALSE`).
#' @param ids Ids of drawn shapes.
#' @param replace Whether to remove the shapes `ids` after drawing their
#'   clipped copies.
#' @param tags Tags of the shapes to clip (see [tagged3d()]), instead of
#'   `ids`.
#' @return `clipMesh3d()`: the clipped mesh (its vertices renumbered, new
#'   ones on the boundary), or with `plot = TRUE` the ids [shade3d()]
#'   returns. `clipObj3d()`: the ids of the clipped shapes, one for each of
#'   `ids` (the old id where nothing was cut).
#' @seealso [contourLines3d()], [filledContour3d()], [clipplanes3d()]
#' @examples
#' # A sphere-like ball cut by a curved bound
#' ball <- subdivision3d(icosahedron3d(col = "red"), depth = 2)
#' ball$vb[4, ] <- apply(ball$vb[1:3, ], 2, function(v) sqrt(sum(v^2)))
#' cut <- clipMesh3d(ball, fn = function(x, y, z) x + y, bound = 0.3)
#' open3d(windowRect = c(0, 0, 256, 256))
#' shade3d(cut)
#' wire3d(getBoundary3d(cut), lwd = 2)
#' # The same with clipObj3d, on a cube drawn first
#' vecnorm <- function(vals) apply(vals, 1, function(row) sqrt(sum(row^2)))
#' clear3d()
#' id <- shade3d(cube3d(col = "green"))
#' clipObj3d(id, fn = vecnorm, bound = sqrt(2), minVertices = 200)
#' close3d()
#' @export
clipMesh3d <- function(mesh, fn, bound = 0, greater = TRUE, minVertices = 0, plot = FALSE,
                       keepValues = FALSE) {
  check_mesh(mesh, "mesh")
  bound <- check_number(bound, "bound")
  check_flag(greater, "greater")
  minVertices <- check_number(minVertices, "minVertices", min = 0)
  check_flag(plot, "plot")
  check_flag(keepValues, "keepValues")
  fun <- if (is.numeric(fn) || is.null(fn)) NULL else vertex_function(fn, "fn", parent.frame())
  mesh <- as.tmesh3d.mesh3d(mesh)
  if (!is.null(fun)) mesh <- subdivide_to(mesh, minVertices)
  values <- mesh_values(mesh, fn, fun, "fn")
  side <- if (greater) values - bound else bound - values
  out <- clip_to_side(mesh, side)
  if (keepValues && !plot) {
    out$values <- if (greater) out$values + bound else bound - out$values
  } else {
    out$values <- NULL
  }
  if (plot) return(shade3d(out))
  out
}

#' @rdname clipMesh3d
#' @export
clipObj3d <- function(ids = tagged3d(tags), fn, bound = 0, greater = TRUE, minVertices = 0,
                      replace = TRUE, tags) {
  ensure_device3d()
  fun <- vertex_function(fn, "fn", parent.frame())
  bound <- check_number(bound, "bound")
  check_flag(greater, "greater")
  check_flag(replace, "replace")
  if (!is.numeric(minVertices) || !length(minVertices) || anyNA(minVertices) ||
      any(minVertices < 0)) {
    stop_arg("minVertices", "must be numbers >= 0")
  }
  shapes <- ids3d()
  if (!is.numeric(ids) || anyNA(ids)) stop_arg("ids", "must be shape ids")
  given_names <- names(ids)
  ids <- as.integer(ids)
  faced <- c("triangles", "quads", "surface", "planes", "polygons")
  drawable <- c(faced, "points", "lines", "linestrip")
  for (id in ids) {
    kind <- as.character(shapes$type[shapes$id == id])
    if (!length(kind)) stop_arg("ids", sprintf("holds %d, which is not a shape of the current subscene", id))
    if (!kind %in% drawable) {
      stop_arg("ids", sprintf("holds %d, a shape of type \"%s\": clipObj3d() clips faces, points and lines",
                              id, kind))
    }
  }
  minVertices <- rep_len(minVertices, length(ids))
  # Everything is computed before anything is drawn; the drawing itself
  # is undone if it fails part way.
  plans <- lapply(seq_along(ids), function(k) {
    id <- ids[k]
    kind <- as.character(shapes$type[shapes$id == id])
    mesh <- as.mesh3d.rglId(id)
    material <- material3d(id = id)
    material$color <- material$alpha <- material$isTransparent <- NULL
    if (kind %in% faced) {
      mesh$ip <- mesh$is <- NULL
      mesh <- subdivide_to(as.tmesh3d.mesh3d(mesh), minVertices[k])
    } else if (length(mesh$is)) {
      mesh <- subdivide_segments_to(mesh, minVertices[k])
    }
    values <- fun(t(mesh_xyz(mesh)))
    check_fn_values(values, ncol(mesh$vb), "fn")
    side <- if (greater) values - bound else bound - values
    if (all(side >= 0)) return(NULL)
    clipped <- clip_to_side(mesh, side)
    clipped$values <- NULL
    clipped$material <- utils::modifyList(material, clipped$material)
    clipped
  })
  result <- ids
  drawn <- integer()
  ok <- FALSE
  on.exit(if (!ok) undraw(drawn))
  for (k in seq_along(ids)) {
    if (is.null(plans[[k]])) next
    new <- shade3d(plans[[k]])
    drawn <- c(drawn, new)
    result[k] <- if (length(new)) new[1] else NA_integer_
  }
  ok <- TRUE
  if (replace) for (k in seq_along(ids)) if (!is.null(plans[[k]])) pop3d(id = ids[k])
  names(result) <- given_names
  structure(result, class = "rglId")
}

# `fn` as a function of an n x 3 matrix of vertices: a name ("x", "y", "z"
# or a function's), a function of x, y, z, or a function of the matrix.
vertex_function <- function(fn, name, envir) {
  if (is.character(fn)) {
    if (length(fn) != 1L || is.na(fn)) stop_arg(name, "must name one function")
    fn <- switch(fn,
      x = function(xyz) xyz[, 1], y = function(xyz) xyz[, 2], z = function(xyz) xyz[, 3],
      tryCatch(get(fn, envir = envir, mode = "function"),
               error = function(e) stop_arg(name, sprintf("names \"%s\", which is not a function", fn))))
  }
  if (!is.function(fn)) {
    stop_arg(name, "must be a function, the name of one, or values at the vertices")
  }
  if (all(c("x", "y", "z") %in% names(formals(fn)))) {
    of_xyz <- fn
    fn <- function(xyz) of_xyz(x = xyz[, 1], y = xyz[, 2], z = xyz[, 3])
  }
  fn
}

# The values at the mesh's vertices: `fn` itself when numeric, the mesh's
# own when NULL, else `fun` at the vertices; one finite value per vertex.
mesh_values <- function(mesh, fn, fun, name) {
  n <- ncol(mesh$vb)
  values <- if (is.numeric(fn)) {
    fn
  } else if (is.null(fn)) {
    if (is.null(mesh$values)) stop_arg(name, "can only be NULL if the mesh holds 'values'")
    mesh$values
  } else {
    fun(t(mesh_xyz(mesh)))
  }
  check_fn_values(values, n, name)
}

check_fn_values <- function(values, n, name) {
  if (!is.numeric(values) || length(values) != n) {
    stop_arg(name, sprintf("must give one number per vertex (%d), not %d values", n,
                           length(values)))
  }
  if (anyNA(values)) stop_arg(name, "must not give NA values")
  as.double(values)
}

# Subdivides (without deforming) until the mesh has `min` vertices, or
# dividing adds none.
subdivide_to <- function(mesh, min) {
  n <- ncol(mesh$vb)
  while (n < min) {
    mesh <- normalize.mesh3d(divide.mesh3d(mesh))
    if (ncol(mesh$vb) <= n) break
    n <- ncol(mesh$vb)
  }
  mesh
}

# Halves every segment of the mesh until it has `min` vertices (a segment
# whose ends are both cut away is dropped, so long ones are split first).
# A new vertex takes the colour of the segment's first end.
subdivide_segments_to <- function(mesh, min) {
  per_vertex <- identical(mesh$meshColor, "vertices") && length(mesh$material$color) > 1L
  colours <- if (per_vertex) rep_len(mesh$material$color, ncol(mesh$vb))
  while (ncol(mesh$vb) < min && length(mesh$is)) {
    xyz <- mesh_xyz(mesh)
    is <- matrix(mesh$is, nrow = 2)
    n <- ncol(xyz)
    mid <- (xyz[, is[1, ], drop = FALSE] + xyz[, is[2, ], drop = FALSE]) / 2
    m <- n + seq_len(ncol(is))
    mesh$vb <- rbind(cbind(xyz, mid), 1)
    mesh$is <- matrix(rbind(is[1, ], m, m, is[2, ]), nrow = 2)
    if (per_vertex) colours <- c(colours, colours[is[1, ]])
  }
  if (per_vertex) mesh$material$color <- colours
  mesh$normals <- NULL
  mesh
}

# The mesh (triangles, segments and points, no quads) cut to where `side`
# (a value per vertex) is >= 0; the result holds the side's values, 0 on the
# cut, in `values`.
clip_to_side <- function(mesh, side) {
  n <- ncol(mesh$vb)
  xyz <- mesh_xyz(mesh)
  normals <- mesh$normals
  if (!is.null(normals) && nrow(normals) == 4L) normals <- normals[1:3, , drop = FALSE] / rep(normals[4, ], each = 3)
  mode <- if (is.null(mesh$meshColor)) "vertices" else mesh$meshColor
  material <- mesh$material
  per_vertex <- Filter(function(p) mode == "vertices" && length(material[[p]]) == n && n > 1L,
                       c("color", "alpha"))
  rgb <- if ("color" %in% per_vertex) grDevices::col2rgb(material$color) else NULL
  keep <- side >= 0
  # New vertices, one per crossed edge (kept end `a`, dropped end `b`).
  new_a <- integer()
  new_b <- integer()
  new_key <- numeric()
  cut_vertex <- function(a, b) {
    key <- a * (n + 1) + b
    fresh <- unique(key[!key %in% new_key])
    if (length(fresh)) {
      at <- match(fresh, key)
      new_key <<- c(new_key, fresh)
      new_a <<- c(new_a, a[at])
      new_b <<- c(new_b, b[at])
    }
    n + match(key, new_key)
  }
  # Faces, per face: "faces" colours follow the face they came from.
  it <- if (length(mesh$it)) matrix(as.integer(mesh$it), nrow = 3) else matrix(integer(), 3, 0)
  nt <- ncol(it)
  face_colour <- NULL
  if (mode %in% c("faces", "legacy") && nt) {
    pick <- if (mode == "faces") seq_len(nt) else 3L * seq_len(nt) - 2L
    face_colour <- lapply(c(color = "color", alpha = "alpha"), function(p) {
      v <- material[[p]]
      if (length(v) > 1L) rep_len(v, max(pick))[pick]
    })
  }
  out_faces <- matrix(integer(), 3, 0)
  out_from <- integer()
  if (nt) {
    kept <- matrix(keep[it], nrow = 3)
    count <- colSums(kept)
    whole <- which(count == 3L)
    out_faces <- it[, whole, drop = FALSE]
    out_from <- whole
    one <- which(count == 1L)
    if (length(one)) {
      r <- apply(kept[, one, drop = FALSE], 2, which)
      g <- it[cbind(r, one)]
      b1 <- it[cbind(r %% 3L + 1L, one)]
      b2 <- it[cbind((r + 1L) %% 3L + 1L, one)]
      f <- it[, one, drop = FALSE]
      f[cbind(r %% 3L + 1L, seq_along(one))] <- cut_vertex(g, b1)
      f[cbind((r + 1L) %% 3L + 1L, seq_along(one))] <- cut_vertex(g, b2)
      out_faces <- cbind(out_faces, f)
      out_from <- c(out_from, one)
    }
    two <- which(count == 2L)
    if (length(two)) {
      r <- apply(!kept[, two, drop = FALSE], 2, which)
      b <- it[cbind(r, two)]
      g1 <- it[cbind(r %% 3L + 1L, two)]
      g2 <- it[cbind((r + 1L) %% 3L + 1L, two)]
      n1 <- cut_vertex(g1, b)
      n2 <- cut_vertex(g2, b)
      out_faces <- cbind(out_faces, rbind(n1, g1, g2), rbind(n1, g2, n2))
      out_from <- c(out_from, two, two)
    }
    o <- order(out_from)
    out_faces <- out_faces[, o, drop = FALSE]
    out_from <- out_from[o]
  }
  # Segments: shortened to their kept part.
  out_segments <- NULL
  if (length(mesh$is)) {
    is <- matrix(as.integer(mesh$is), nrow = 2)
    k1 <- keep[is[1, ]]
    k2 <- keep[is[2, ]]
    s <- is[, k1 | k2, drop = FALSE]
    a_in <- (k1 & !k2)[k1 | k2]
    b_in <- (!k1 & k2)[k1 | k2]
    if (any(a_in)) s[2, a_in] <- cut_vertex(s[1, a_in], s[2, a_in])
    if (any(b_in)) s[1, b_in] <- cut_vertex(s[2, b_in], s[1, b_in])
    out_segments <- s
  }
  out_points <- if (length(mesh$ip)) {
    ip <- as.integer(mesh$ip)
    ip[keep[ip]]
  }
  # The new vertices, where `side` is 0 along each edge.
  t_cut <- side[new_a] / (side[new_a] - side[new_b])
  mix <- function(m) {
    if (!length(new_a)) return(m)
    cbind(m, m[, new_a, drop = FALSE] * rep(1 - t_cut, each = nrow(m)) +
             m[, new_b, drop = FALSE] * rep(t_cut, each = nrow(m)))
  }
  result <- mesh
  moved <- mix(xyz)
  result$vb <- rbind(moved, rep(1, ncol(moved)))
  if (!is.null(normals)) result$normals <- mix(normals)
  if (!is.null(mesh$texcoords)) result$texcoords <- mix(mesh$texcoords)
  if (!is.null(rgb)) {
    mixed <- mix(rgb)
    result$material$color <- grDevices::rgb(mixed[1, ], mixed[2, ], mixed[3, ], maxColorValue = 255)
  }
  if ("alpha" %in% per_vertex) result$material$alpha <- as.vector(mix(matrix(material$alpha, 1)))
  if (!is.null(face_colour)) {
    for (p in c("color", "alpha")) {
      if (!is.null(face_colour[[p]])) result$material[[p]] <- face_colour[[p]][out_from]
    }
    result$meshColor <- "faces"
  }
  result$values <- c(side, rep(0, length(new_a)))
  result$it <- if (ncol(out_faces)) out_faces
  result$is <- out_segments
  result$ip <- out_points
  result$ib <- NULL
  drop_unused_vertices(result)
}
