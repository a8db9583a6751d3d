#' The regular solids and other ready-made meshes
#'
#' rgl's ready-made [mesh3d()] objects: `cube3d()` (quads, the cube from -1
#' to 1), `tetrahedron3d()`, `octahedron3d()`, `icosahedron3d()` and
#' `dodecahedron3d()` (triangles, its pentagons split in three),
#' `cuboctahedron3d()` (triangles and quads) and `oh3d()` (the letter "o" and
#' "h" in rgl's logo, quads), with rgl's vertices and faces, so that they draw
#' and number alike. `trans` transforms them (a 4 x 4 matrix as
#' [rotationMatrix()] gives); `...` becomes their material.
#'
#' @param trans A 4 x 4 transformation matrix applied to the solid.
#' @param ... Material properties (`col` may stand for `color`).
#' @return A `mesh3d` object.
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' shade3d(translate3d(tetrahedron3d(col = "red"), 0, 0, 0))
#' shade3d(translate3d(cube3d(col = "green"), 3, 0, 0))
#' shade3d(translate3d(octahedron3d(col = "blue"), 6, 0, 0))
#' shade3d(translate3d(dodecahedron3d(col = "cyan"), 9, 0, 0))
#' shade3d(translate3d(icosahedron3d(col = "magenta"), 12, 0, 0))
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @name solids3d
NULL

solid3d <- function(vb, trans, material, triangles = NULL, quads = NULL) {
  trans <- check_transform(trans, "trans")
  mesh <- mesh3d(vertices = vb, triangles = triangles, quads = quads,
                 material = fix_material_names(material))
  transform3d(mesh, trans)
}

#' @rdname solids3d
#' @export
cube3d <- function(trans = identityMatrix(), ...) {
  # The corners in binary order: x fastest.
  vb <- t(as.matrix(expand.grid(x = c(-1, 1), y = c(-1, 1), z = c(-1, 1))))
  solid3d(vb, trans, list(...),
          quads = c(1, 3, 4, 2,  3, 7, 8, 4,  2, 4, 8, 6,  1, 5, 7, 3,  1, 2, 6, 5,  5, 6, 8, 7))
}

#' @rdname solids3d
#' @export
tetrahedron3d <- function(trans = identityMatrix(), ...) {
  vb <- matrix(c(-1, -1, -1,  1, 1, -1,  1, -1, 1,  -1, 1, 1), nrow = 3)
  solid3d(vb, trans, list(...), triangles = c(1, 2, 3,  3, 2, 4,  4, 2, 1,  1, 3, 4))
}

#' @rdname solids3d
#' @export
octahedron3d <- function(trans = identityMatrix(), ...) {
  vb <- matrix(c(-1, 0, 0,  1, 0, 0,  0, -1, 0,  0, 1, 0,  0, 0, -1,  0, 0, 1), nrow = 3)
  solid3d(vb, trans, list(...),
          triangles = c(1, 5, 3,  1, 3, 6,  1, 4, 5,  1, 6, 4,
                        2, 3, 5,  2, 6, 3,  2, 5, 4,  2, 4, 6))
}

# 1/phi, phi the golden ratio, and 1 - 1/phi.
golden_inverse <- (sqrt(5) - 1) / 2

#' @rdname solids3d
#' @export
icosahedron3d <- function(trans = identityMatrix(), ...) {
  g <- golden_inverse
  # Three golden rectangles, in the planes x = 0, z = 0 and y = 0.
  vb <- matrix(c(0, g, 1,  0, g, -1,  0, -g, 1,  0, -g, -1,
                 g, 1, 0,  g, -1, 0,  -g, 1, 0,  -g, -1, 0,
                 1, 0, g,  -1, 0, g,  1, 0, -g,  -1, 0, -g), nrow = 3)
  solid3d(vb, trans, list(...),
          triangles = c(1, 3, 9,  1, 9, 5,  1, 5, 7,  1, 7, 10,  1, 10, 3,
                        4, 12, 2,  4, 2, 11,  4, 11, 6,  4, 6, 8,  4, 8, 12,
                        9, 3, 6,  5, 9, 11,  7, 5, 2,  10, 7, 12,  3, 10, 8,
                        2, 12, 7,  11, 2, 5,  6, 11, 9,  8, 6, 3,  12, 8, 10))
}

#' @rdname solids3d
#' @export
dodecahedron3d <- function(trans = identityMatrix(), ...) {
  g <- golden_inverse
  h <- 1 - g
  cube <- t(as.matrix(expand.grid(c(-g, g), c(-g, g), c(-g, g))))
  vb <- cbind(cube, matrix(c(0, -h, 1,  0, h, 1,  0, -h, -1,  0, h, -1,
                             -h, 1, 0,  h, 1, 0,  -h, -1, 0,  h, -1, 0,
                             1, 0, -h,  1, 0, h,  -1, 0, -h,  -1, 0, h), nrow = 3))
  # The twelve pentagons, each split into a fan of three triangles.
  pentagons <- dodecahedron_pentagons()
  solid3d(vb, trans, list(...), triangles = c(pentagons[c(1, 2, 3, 1, 3, 4, 1, 4, 5), ]))
}

# The dodecahedron's pentagons as rgl numbers them, each from the corner
# its fan of triangles shares.
dodecahedron_pentagons <- function() {
  matrix(c(1, 11, 2, 16, 15,  1, 15, 5, 20, 19,  1, 19, 3, 12, 11,
           2, 11, 12, 4, 17,  2, 17, 18, 6, 16,  3, 13, 14, 4, 12,
           3, 19, 20, 7, 13,  4, 14, 8, 18, 17,  5, 9, 10, 7, 20,
           5, 15, 16, 6, 9,  6, 18, 8, 10, 9,  7, 10, 8, 14, 13), nrow = 5)
}

#' @rdname solids3d
#' @export
cuboctahedron3d <- function(trans = identityMatrix(), ...) {
  vb <- matrix(c(-1, -1, 0,  -1, 1, 0,  1, -1, 0,  1, 1, 0,
                 -1, 0, -1,  -1, 0, 1,  1, 0, -1,  1, 0, 1,
                 0, -1, -1,  0, -1, 1,  0, 1, -1,  0, 1, 1), nrow = 3)
  solid3d(vb, trans, list(...),
          triangles = c(1, 5, 9,  1, 10, 6,  2, 11, 5,  2, 6, 12,
                        3, 9, 7,  3, 8, 10,  4, 7, 11,  4, 12, 8),
          quads = c(1, 6, 2, 5,  1, 9, 3, 10,  2, 12, 4, 11,  3, 7, 4, 8,
                    5, 11, 7, 9,  6, 10, 8, 12))
}

#' @rdname solids3d
#' @export
oh3d <- function(trans = identityMatrix(), ...) {
  # A 4 x 4 x 2 block of vertices; the quads outline rgl's "oh".
  vb <- t(as.matrix(expand.grid(x = c(-1.5, -0.5, 0.5, 1.5), y = c(-1.5, -0.5, 0.5, 1.5),
                                z = c(-0.5, 0.5))))
  quads <- c(1, 5, 6, 2,  2, 6, 7, 3,  3, 7, 8, 4,  5, 9, 10, 6,  7, 11, 12, 8,
             9, 13, 14, 10,  10, 14, 15, 11,  11, 15, 16, 12,
             17, 18, 22, 21,  18, 19, 23, 22,  19, 20, 24, 23,  21, 22, 26, 25,
             23, 24, 28, 27,  25, 26, 30, 29,  26, 27, 31, 30,  27, 28, 32, 31,
             1, 2, 18, 17,  2, 3, 19, 18,  3, 4, 20, 19,  6, 22, 23, 7,
             10, 11, 27, 26,  13, 29, 30, 14,  14, 30, 31, 15,  15, 31, 32, 16,
             17, 21, 5, 1,  21, 25, 9, 5,  25, 29, 13, 9,  4, 8, 24, 20,
             8, 12, 28, 24,  12, 16, 32, 28,  6, 10, 26, 22,  7, 23, 27, 11)
  solid3d(vb, trans, list(...), quads = quads)
}
