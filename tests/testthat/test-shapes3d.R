# cylinder3d(), ellipse3d(), triangulate(), polygon3d(), extrude3d() and turn3d(),
# against rgl 1.0.1's values (ref/mesh3d-rgl.rds, tools/mesh3d-rgl-values.R).

rgl_values <- readRDS(test_path("ref", "mesh3d-rgl.rds"))

euclid <- function(vb) vb[1:3, , drop = FALSE] / rep(vb[4, ], each = 3)
unit_columns <- function(n) n[1:3, , drop = FALSE] / rep(sqrt(colSums(n[1:3, , drop = FALSE]^2)), each = 3)

expect_like_rgl <- function(mesh, name, parts = c("vb", "it", "ib", "normals")) {
  e <- rgl_values[[name]]
  for (part in parts) {
    a <- mesh[[part]]
    b <- e[[part]]
    if (!length(b)) {
      expect_length(a, 0)
      next
    }
    if (part == "vb") {
      a <- euclid(a)
      b <- euclid(b)
    }
    if (part == "normals") {
      a <- unit_columns(a)
      b <- unit_columns(b)
    }
    expect_equal(unname(a), unname(b), ignore_attr = TRUE, tolerance = 1e-10,
                 label = paste(name, part))
  }
}

triangle_area <- function(tri, x, y) {
  sum(apply(tri, 2, function(t) {
    ((x[t[2]] - x[t[1]]) * (y[t[3]] - y[t[1]]) - (x[t[3]] - x[t[1]]) * (y[t[2]] - y[t[1]])) / 2
  }))
}

local_device3d <- function(env = parent.frame()) {
  id <- open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  withr::defer(if (id %in% rglvtk:::rglvtk_device_ids()) close3d(id), envir = env)
  id
}

test_that("cylinder3d() builds rgl's tubes", {
  expect_like_rgl(cylinder3d(cbind(1:3, 0, 0), radius = 0.5, sides = 6), "cyl")
  expect_like_rgl(cylinder3d(cbind(c(0, 1, 2, 3), c(0, 1, 0, 1), 0), radius = c(1, 0.5, 0.5, 1),
                             sides = 5, closed = -2), "cyl_closed")
  ring <- cylinder3d(rbind(c(1, 0, 0), c(0, 1, 0), c(-1, 0, 0), c(0, -1, 0), c(1, 0, 0)),
                     radius = 0.1, sides = 4, closed = 1)
  expect_true(all(ring$ib <= 16))
  expect_equal(cylinder3d(cbind(1:2, 0, 0), col = "red")$material, list(color = "red"))
  expect_error(cylinder3d(cbind(1, 0, 0)), "'center'")
  expect_error(cylinder3d(cbind(1:3, 0, 0), sides = 2), "'sides'")
  expect_error(cylinder3d(cbind(1:3, 0, 0), closed = 5), "'closed'")
  expect_error(cylinder3d(cbind(1:3, 0, 0), section = 1:3), "'section'")
})

test_that("ellipse3d() builds rgl's ellipsoids, also of models", {
  expect_like_rgl(ellipse3d(diag(3), subdivide = 2), "ell")
  expect_like_rgl(ellipse3d(matrix(c(2, 1, 0, 1, 2, 0, 0, 0, 1), 3), centre = c(1, 2, 3),
                            level = 0.9, subdivide = 2, smooth = FALSE), "ell_c")
  fit <- lm(mpg ~ wt + qsec, data = mtcars)
  e <- ellipse3d(fit, subdivide = 2)
  expect_like_rgl(e, "ell_lm")
  expect_equal(c(e$xlab, e$ylab, e$zlab), c("(Intercept)", "wt", "qsec"))
  g <- glm(carb ~ wt + qsec, data = mtcars, family = poisson)
  eg <- ellipse3d(g, subdivide = 1)
  expect_s3_class(eg, "mesh3d")
  expect_equal(rowMeans(euclid(eg$vb)), unname(coef(g)), tolerance = 0.2)
  expect_error(ellipse3d(matrix(1, 2, 2)), "'x'")
  expect_error(ellipse3d(-diag(3)), "positive definite")
  expect_error(ellipse3d(diag(3), level = 2), "'level'")
  expect_error(ellipse3d(diag(3), which = 1:2), "'which'")
})

test_that("turn3d() and extrude3d() build rgl's solids", {
  expect_like_rgl(turn3d(c(0, 1, 1, 0), c(1, 1, 2, 2), n = 6), "turn")
  x <- c(0, 1, 1, 0)
  y <- c(0, 0, 1, 1)
  e <- extrude3d(x, y, thickness = 2)
  expect_like_rgl(e, "extrude", c("vb", "ib"))
  # The caps: two triangles each, covering the square, the top facing up.
  expect_equal(ncol(e$it), 4L)
  expect_equal(triangle_area(e$it[, 1:2] , c(x, x), c(y, y)), 1)
  expect_equal(triangle_area(e$it[, 3:4], c(x, x), c(y, y)), -1)
  s <- turn3d(c(0, 1, 2), c(0, 1, 0), n = 8, smooth = TRUE)
  expect_equal(dim(s$normals), c(3L, 24L))
  expect_error(turn3d(1:3, c(1, -1, 1)), "'y'")
  expect_error(extrude3d(x, y, thickness = NA), "'thickness'")
})

test_that("triangulate() clips ears, handles holes and reports successors", {
  sq <- triangulate(c(0, 1, 1, 0), c(0, 0, 1, 1))
  expect_equal(dim(sq), c(3L, 2L))
  expect_equal(attr(sq, "nextvert"), attr(rgl_values$triangulate_sq, "nextvert"))
  x <- c(0, 4, 4, 0, NA, 1, 1, 3, 3)
  y <- c(0, 0, 4, 4, NA, 1, 3, 3, 1)
  holed <- triangulate(x, y)
  expect_equal(attr(holed, "nextvert"), attr(rgl_values$triangulate_hole, "nextvert"))
  expect_equal(triangle_area(holed, x, y), 12)
  expect_false(anyNA(holed))
  theta <- seq(0, 2 * pi, length.out = 11)[-11]
  r <- rep(c(2, 1), 5)
  star <- triangulate(r * cos(theta), r * sin(theta))
  expect_equal(ncol(star), ncol(rgl_values$triangulate_star))
  expect_equal(triangle_area(star, r * cos(theta), r * sin(theta)),
               rglvtk:::signed_area(r * cos(theta), r * sin(theta)))
  # Clockwise input gives counter-clockwise triangles.
  cw <- triangulate(c(0, 0, 1, 1), c(0, 1, 1, 0))
  expect_equal(triangle_area(cw, c(0, 0, 1, 1), c(0, 1, 1, 0)), 1)
  # Points in a vertical plane are triangulated in it.
  expect_equal(ncol(triangulate(c(0, 1, 1, 0), rep(0, 4), c(0, 0, 1, 1))), 2L)
  expect_error(triangulate(1:2, 1:2), "'x'")
  expect_error(triangulate(c(0, 1, 1, 0), c(0, 0, 1, 1), partial = "no"), "'partial'")
})

test_that("polygon3d() fills or outlines, and checks first", {
  local_device3d()
  theta <- seq(0, 2 * pi, length.out = 11)[-11]
  r <- rep(c(2, 1), 5)
  id <- polygon3d(r * cos(theta), r * sin(theta), 0, col = "gold")
  expect_named(id, "triangles")
  expect_equal(rgl.scene()$shapes$primitives, 8)
  m <- polygon3d(c(0, 1, 1, 0), c(0, 0, 1, 1), 1, plot = FALSE)
  expect_s3_class(m, "mesh3d")
  expect_equal(m$vb[3, ], rep(1, 4))
  loop <- polygon3d(c(0, 1, 1, NA, 3, 4, 4), c(0, 0, 1, NA, 0, 0, 1), 0, fill = FALSE,
                    plot = FALSE)
  expect_equal(nrow(loop), 9L)
  expect_true(is.na(loop[5, 1]))
  expect_equal(loop[4, ], loop[1, ])
  m2 <- polygon3d(0, c(0, 1, 1, 0), c(0, 0, 1, 1), coords = 2:3, plot = FALSE)
  expect_equal(ncol(m2$it), 2L)
  before <- rgl.scene()$shapes
  expect_error(polygon3d(c(0, 1, 1), c(0, 0, 1), 0, fill = NA), "'fill'")
  expect_error(polygon3d(c(0, 1, 1), c(0, 0, 1), 0, coords = c(1, 1)), "'coords'")
  expect_error(polygon3d(c(0, 1, 1), c(0, 0, 1), 0, color = "nocolour"), "'color'")
  expect_equal(rgl.scene()$shapes, before)
})

test_that("arrow3d() builds its four kinds in the screen's plane", {
  local_device3d()
  points3d(c(0, 1), c(0, 1), c(0, 1))
  fov <- par3d("FOV")
  m <- arrow3d(c(0, 0, 0), c(1, 1, 1), plot = FALSE)
  expect_s3_class(m, "mesh3d")
  expect_equal(par3d("FOV"), fov)  # the perspective comes back
  v <- euclid(m$vb)
  # The arrow spans p0 to p1 (its faces lie half its thickness off them).
  expect_lt(min(sqrt(colSums((v - c(1, 1, 1))^2))), 0.05)
  expect_lt(min(sqrt(colSums((v - c(0, 0, 0))^2))), 0.05)
  lines <- arrow3d(c(0, 0, 0), c(1, 1, 1), type = "lines", n = 4, plot = FALSE)
  expect_equal(dim(lines), c(10L, 3L))
  expect_equal(lines[2, ], c(1, 1, 1), tolerance = 1e-6)
  flat <- arrow3d(c(0, 0, 0), c(1, 1, 1), type = "flat", plot = FALSE)
  expect_equal(dim(flat), c(8L, 3L))
  rot <- arrow3d(c(0, 0, 0), c(1, 1, 1), type = "rotation", n = 6, plot = FALSE)
  expect_s3_class(rot, "mesh3d")
  before <- nrow(rgl.scene()$shapes)
  ids <- arrow3d(c(0, 0, 0), c(1, 1, 1), col = "red")
  expect_equal(nrow(rgl.scene()$shapes), before + length(ids))
  expect_error(arrow3d(c(0, 0, 0), c(0, 0, 0)), "'p1'")
  expect_error(arrow3d(c(0, 0), c(1, 1, 1)), "'p0'")
  expect_error(arrow3d(type = "curly"), "'type'")
  expect_error(arrow3d(spriteOrigin = c(0, 0, 0)), "'spriteOrigin'")
  expect_error(arrow3d(col = "nocolour"), "'col")
  expect_equal(nrow(rgl.scene()$shapes), before + length(ids))
})
