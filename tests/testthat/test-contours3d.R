# contourLines3d() and filledContour3d(), against what rgl 1.0.1 computed
# (ref/rexports-rgl.rds, tools/rexports-rgl-values.R), and drawn.

volcano_mesh <- function() grid_mesh(volcano[seq(1, 87, by = 4), seq(1, 61, by = 4)])

test_that("contourLines3d() finds rgl's segments", {
  cube <- subdivision3d(cube3d(), deform = FALSE)
  lines <- contourLines3d(cube, plot = FALSE)
  expect_equal(lines, rexports_rgl$contour_cube, ignore_attr = TRUE)
  expect_named(lines, c("x", "y", "z", "fn", "level"))
  expect_true(all(abs(lines$z - lines$level) < 1e-12))
  two <- contourLines3d(icosahedron3d(), fn = list(a = "x", b = function(x, y, z) x + y),
                        levels = c(-0.5, 0.5), plot = FALSE)
  expect_equal(two, rexports_rgl$contour_two, ignore_attr = TRUE, tolerance = 1e-12)
  expect_setequal(unique(two$fn), c("a", "b"))
  expect_equal(two$x[two$fn == "a"], two$level[two$fn == "a"], tolerance = 1e-12)
})

test_that("contourLines3d() on a surface: rgl's levels and segments", {
  dev <- local_device_tools()
  m <- volcano_mesh()
  lines <- contourLines3d(m, plot = FALSE, nlevels = 5)
  expected <- rexports_rgl$contour_volcano
  expect_equal(sort(unique(lines$level)), sort(unique(expected$level)))
  expect_equal(lines, expected, ignore_attr = TRUE, tolerance = 1e-12)
})

test_that("contourLines3d() draws segments on the shapes it is given", {
  dev <- local_device_tools()
  z <- 2 * volcano[seq(1, 87, by = 4), seq(1, 61, by = 4)]
  id <- persp3d(10 * seq_len(nrow(z)), 10 * seq_len(ncol(z)), z, axes = FALSE, box = FALSE,
                polygon_offset = 1)
  lines <- contourLines3d(id, plot = FALSE, levels = c(250, 300))
  seg <- contourLines3d(id, levels = c(250, 300), col = "red")
  shapes <- rgl.scene()$shapes
  expect_equal(shapes$kind[shapes$id == seg], "lines")
  expect_equal(shapes$vertices[shapes$id == seg], nrow(lines))
  expect_equal(unique(material3d("color", id = seg)), "#FF0000")
  expect_error(contourLines3d(id, nlevels = 0), "'nlevels' must be between 1")
  expect_error(contourLines3d(id, levels = NA), "'levels' must be numbers")
  expect_error(contourLines3d(id, fn = "nonexistent_function_x"), "'fn' names")
  expect_error(contourLines3d(12345), "'obj' holds 12345")
  expect_equal(rgl.scene()$shapes, shapes)   # unchanged by the errors
})

test_that("filledContour3d() colours rgl's bands", {
  dev <- local_device_tools()
  m <- volcano_mesh()
  fc <- filledContour3d(m, nlevels = 5, plot = FALSE)
  expected <- rexports_rgl$filled_volcano
  levels <- pretty(range(m$vb[3, ]), 5)
  expect_equal(levels, expected$levels)
  expect_identical(fc$meshColor, "faces")
  expect_equal(length(fc$material$color), ncol(fc$it))
  expect_equal(sort(unique(fc$material$color)), expected$col)
  areas <- vapply(expected$col, function(cl) {
    sub <- fc
    sub$it <- fc$it[, fc$material$color == cl, drop = FALSE]
    mesh_area(sub)
  }, 1)
  expect_equal(areas, expected$area, tolerance = 1e-10)
  # The bands cover the surface (a triangle flat at a level is in both its bands).
  expect_equal(sum(areas), mesh_area(m), tolerance = 1e-3)
  withv <- filledContour3d(m, levels = c(100, 150, 200), plot = FALSE, keepValues = TRUE,
                           col = c("red", "blue"))
  expect_true(all(withv$values >= 100 - 1e-9 & withv$values <= 200 + 1e-9))
  expect_equal(sort(unique(withv$material$color)), c("#0000FF", "#FF0000"))
  expect_error(filledContour3d(m, levels = 1), "'levels' must be at least 2")
  expect_error(filledContour3d(m, levels = c(1, 3, 2)), "'levels' must be increasing or decreasing")
  expect_error(filledContour3d(m, fn = c("x", "y")), "'fn' must be one function")
  expect_error(filledContour3d(m, col = "nocolour"), "'col' contains an unknown colour")
})

test_that("filledContour3d() of ids draws the bands and replaces the shapes", {
  dev <- local_device_tools()
  z <- volcano[seq(1, 87, by = 4), seq(1, 61, by = 4)]
  id <- surface3d(seq_len(nrow(z)), seq_len(ncol(z)), z)
  before <- rgl.scene()$shapes
  expect_error(filledContour3d(id, levels = 5), "'levels'")
  expect_equal(rgl.scene()$shapes, before)
  new <- filledContour3d(id, levels = c(90, 120, 150, 200), col = c("red", "green", "blue"))
  shapes <- rgl.scene()$shapes
  expect_false(id %in% shapes$id)
  expect_true(all(new %in% shapes$id))
  expect_setequal(unique(material3d("color", id = new[1])), c("#FF0000", "#00FF00", "#0000FF"))
  kept <- filledContour3d(new[1], plot = TRUE, replace = FALSE, levels = c(90, 200))
  expect_true(new[1] %in% rgl.scene()$shapes$id)
})
