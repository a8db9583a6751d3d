test_that("rgl.material has the SPEC's defaults", {
  m <- rgl.material()
  expect_equal(m$color[, 1], c(1, 1, 1))  # white, as RGL shipped (SPEC 12)
  expect_identical(m[c("lit", "smooth", "fog", "front", "back", "size", "shininess", "alpha")],
                   list(lit = TRUE, smooth = TRUE, fog = TRUE, front = "fill", back = "fill",
                        size = 1, shininess = 50, alpha = 1))
  expect_identical(m$texture, "")
})

test_that("face styles take the long names and abbreviations", {
  expect_identical(rgl.material(front = "lines", back = "culled")[c("front", "back")],
                   list(front = "line", back = "cull"))
  expect_identical(rgl.material(front = "p", back = "fi")[c("front", "back")],
                   list(front = "point", back = "fill"))
})

test_that("bad material arguments are clear errors naming the argument", {
  expect_error(rgl.material(color = "nocolour"), "'color' contains an unknown colour: \"nocolour\"")
  expect_error(rgl.material(color = NA), "'color' must not contain NA")
  expect_error(rgl.material(color = character()), "'color' must contain at least one colour")
  expect_error(rgl.material(color = list("red")), "'color'")
  expect_error(rgl.material(alpha = 1.5), "'alpha' must be in \\[0, 1\\]")
  expect_error(rgl.material(alpha = -0.1), "'alpha'")
  expect_error(rgl.material(alpha = NA), "'alpha'")
  expect_error(rgl.material(alpha = "a"), "'alpha'")
  expect_error(rgl.material(size = -1), "'size'")
  expect_error(rgl.material(size = 0), "'size' must be greater than 0")
  expect_error(rgl.material(size = Inf), "'size'")
  expect_error(rgl.material(front = "wire"), "'front' must be one of")
  expect_error(rgl.material(back = NA), "'back'")
  expect_error(rgl.material(lit = "yes"), "'lit' must be TRUE or FALSE")
  expect_error(rgl.material(smooth = NA), "'smooth'")
  expect_error(rgl.material(shininess = 200), "'shininess' must be between 0 and 128")
  expect_error(rgl.material(ambient = c("red", "blue")), "'ambient' must be a single colour")
  expect_error(rgl.material(texture = "/no/such/file.png"), "'texture' names no file")
})

test_that("shape calls reject bad input and leave the scene as it was", {
  close_all()
  local_device()
  rgl.points(0, 0, 0)
  before <- rgl.scene()
  expect_error(rgl.triangles(1:4, 1:4, 1:4), "multiple of 3 vertices")
  expect_error(rgl.lines(1:3, 1:3, 1:3), "multiple of 2 vertices")
  expect_error(rgl.quads(1:6, 1:6, 1:6), "multiple of 4 vertices")
  expect_error(rgl.points(c("a", "b"), 1:2, 1:2), "'x' must be numeric, not character")
  expect_error(rgl.points(1:2, 1:2, factor(1:2)), "'z' must be numeric, not factor")
  expect_error(rgl.points(1:2, 1:3, 1:2), "lengths differ")
  expect_error(rgl.points(0, 0, 0, color = "nocolour"), "'color' contains an unknown colour")
  expect_error(rgl.points(0, 0, 0, alpha = 2), "'alpha'")
  expect_error(rgl.points(0, 0, 0, size = -3), "'size'")
  expect_error(rgl.triangles(tri_x, tri_y, tri_z, front = "sideways"), "'front'")
  expect_error(rgl.points(0, 0, 0, colour = "red"), "unknown material argument 'colour'")
  expect_error(rgl.points(0, 0, 0, color = "red", col = "blue"),
               "material argument 'color' given more than once")
  expect_error(rgl.points(0, 0, 0, "red"), "material arguments must be named")
  expect_error(rgl.points(NULL), "'x' must hold coordinates")
  expect_error(rgl.points(complex(real = 1), 0, 0), "'x' must be numeric, not complex")
  expect_identical(rgl.scene(), before)
})

test_that("coordinates may come as a matrix, a list or a data frame in x", {
  close_all()
  local_device()
  m <- cbind(c(0, 1), c(0, 2), c(0, 3))
  rgl.points(m)
  rgl.points(list(x = 1, y = 2, z = 3))
  rgl.points(data.frame(x = 4, y = 5, z = 6))
  expect_identical(rgl.scene()$shapes$vertices, c(2, 1, 1))
  expect_identical(rgl.scene()$bounds, c(0, 4, 0, 5, 0, 6))
  rgl.points(1:3, 1:3, 1:3)  # integers are coordinates too
  expect_identical(rgl.scene()$shapes$vertices[4], 3)
})

test_that("lighting: a face turned to the light is brighter than one turned away", {
  close_all()
  local_device(64, 64)
  # A light fixed in the scene, shining along +z onto the triangle.
  rgl.clear("lights")
  rgl.light(viewpoint.rel = FALSE, specular = "black")
  rgl.triangles(tri_x, tri_y, tri_z, color = "red", specular = "black")
  facing <- snapshot_pixels("lit-facing")[40, 32, ]
  expect_equal(facing, c(255, 0, 0), tolerance = 0.02)
  rgl.clear("lights")
  rgl.light(theta = 60, viewpoint.rel = FALSE, specular = "black")
  slanted <- snapshot_pixels("lit-slanted")[40, 32, ]
  # Diffuse term cos(60 degrees) = 0.5.
  expect_equal(slanted[1], 255 * 0.5, tolerance = 0.03)
  rgl.clear("lights")
  dark <- snapshot_pixels("no-light")[40, 32, ]
  expect_identical(dark, c(0, 0, 0))  # no global ambient light
})

test_that("ambient times the light's ambient, plus emission, adds to a lit face", {
  close_all()
  local_device(64, 64)
  rgl.clear("lights")
  rgl.light(ambient = "#808080", diffuse = "black", specular = "black")
  rgl.triangles(tri_x, tri_y, tri_z, color = "red", ambient = "blue", emission = "#004000")
  px <- snapshot_pixels("ambient")[40, 32, ]
  expect_equal(px, c(0, 0x40, 128), tolerance = 0.03)
  # Unlit shapes ignore the material: the colour as given.
  rgl.clear()
  rgl.triangles(tri_x, tri_y, tri_z, color = "red", ambient = "blue", emission = "green",
                lit = FALSE)
  expect_identical(snapshot_pixels("unlit")[40, 32, ], c(255, 0, 0))
})

test_that("per-vertex colours with a material ambient stay per vertex", {
  close_all()
  local_device(64, 64)
  rgl.clear("lights")
  rgl.light(ambient = "white", diffuse = "black", specular = "black")
  rgl.triangles(tri_x, tri_y, tri_z, color = c("red", "green", "blue"), ambient = "#404040")
  img <- snapshot_pixels("ambient-vertex")
  # Only the ambient term lights it: a uniform grey, whatever the vertex colours.
  inside <- !colour_mask(img, c(0, 0, 0), tol = 0)
  expect_gt(sum(inside), 500)
  expect_true(all(abs(img[, , 1][inside] - 64) <= 1))
  expect_true(all(abs(img[, , 2][inside] - 64) <= 1))
})

# --- depth_test, depth_mask, blend, polygon_offset (vtk/DrawStateActor.h) ----------------

local_flat_view <- function(env = parent.frame()) {
  close_all()
  id <- open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  withr::defer(if (id %in% rglvtk:::rglvtk_device_ids()) {
    rgl.set(id)
    rgl.close()
  }, envir = env)
  bg3d("black")
  view3d(0, 0, fov = 0)
  points3d(c(-1, 1), c(-1, 1), c(-1, 1), col = "black")
  id
}

square <- function(z, half = 0.6, dx = 0, ...) {
  quads3d(c(-half, half, half, -half) + dx, c(-half, -half, half, half), rep(z, 4),
          lit = FALSE, ...)
}

test_that("depth_test decides which of two overlapping shapes shows", {
  local_flat_view()
  middle <- function() snapshot_pixels("depth-test")[32, 32, ]
  square(0.5, col = "blue")            # near, drawn first
  square(-0.5, col = "red")            # far: hidden by the usual test
  expect_equal(middle(), c(0, 0, 255))
  pop3d()
  square(-0.5, col = "red", depth_test = "always")
  expect_equal(middle(), c(255, 0, 0))
  pop3d()
  square(-0.5, col = "red", depth_test = "greater")   # only where something is nearer
  img <- snapshot_pixels("depth-greater")
  expect_equal(img[32, 32, ], c(255, 0, 0))
  pop3d()
  square(-0.5, half = 0.9, col = "red", depth_test = "greater")
  img <- snapshot_pixels("depth-greater-wide")
  expect_equal(img[32, 32, ], c(255, 0, 0))
  expect_equal(img[32, 4, ], c(0, 0, 0))   # outside the blue square: nothing nearer there
  pop3d()
  square(0.9, col = "red", depth_test = "never")
  expect_equal(middle(), c(0, 0, 255))
  expect_identical(material3d(depth_test = "lequal")$depth_test, "less")
  expect_identical(material3d("depth_test"), "lequal")
})

test_that("depth_mask = FALSE: as in rgl 1.0.1, opaque shapes store their depth all the same", {
  local_flat_view()
  square(0.5, col = "blue", depth_mask = FALSE)
  square(-0.5, col = "red")
  expect_equal(snapshot_pixels("depth-mask-opaque")[32, 32, ], c(0, 0, 255))
  # A translucent one leaves the depth alone: what is drawn after it behind it shows.
  clear3d()
  points3d(c(-1, 1), c(-1, 1), c(-1, 1), col = "black")
  square(0.5, col = "blue", alpha = 0.5, depth_mask = FALSE)
  square(-0.5, col = "red")
  expect_false(rgl.scene()$pipeline$depth.peeling)
  expect_equal(snapshot_pixels("depth-mask-translucent")[32, 32, ], c(128, 0, 128),
               tolerance = 0.05)
})

test_that("blend sets the two factors translucent colours are mixed with", {
  local_flat_view()
  square(0, col = "red", alpha = 0.5, dx = -0.3, blend = c("src_alpha", "one"))
  square(0.1, col = "green", alpha = 0.5, dx = 0.3, blend = c("src_alpha", "one"))
  p <- rgl.scene()$pipeline
  expect_false(p$depth.peeling)   # stack order: peeling would ignore the factors
  img <- snapshot_pixels("blend-additive")
  # Added over black: each half its colour, both where they overlap.
  expect_equal(img[32, 32, ], c(128, 128, 0), tolerance = 0.03)
  expect_equal(img[32, 20, ], c(128, 0, 0), tolerance = 0.03)
  clear3d()
  points3d(c(-1, 1), c(-1, 1), c(-1, 1), col = "black")
  square(0, col = "red", alpha = 0.5, dx = -0.3)
  square(0.1, col = "green", alpha = 0.5, dx = 0.3)
  expect_true(rgl.scene()$pipeline$depth.peeling)
  img <- snapshot_pixels("blend-over")
  expect_equal(img[32, 32, ], c(64, 128, 0), tolerance = 0.05)
  # Factors are checked and recycled.
  expect_error(material3d(blend = "plus"), "'blend' must be one of")
  expect_error(material3d(blend = c("one", "one", "one")), "'blend' must be one or two")
  material3d(blend = "one")
  expect_identical(material3d("blend"), c("one", "one"))
})

test_that("polygon_offset pushes filled faces back so lines on them show", {
  local_flat_view()
  # A far quad pulled in front of a nearer one by a large negative offset (units are
  # steps of the 32-bit depth buffer: 1e9 of them a quarter of its range).
  square(0, col = "blue")
  square(-0.02, col = "red")
  expect_equal(snapshot_pixels("offset-none")[32, 32, ], c(0, 0, 255))
  pop3d()
  square(-0.02, col = "red", polygon_offset = c(0, -1e9))
  expect_equal(snapshot_pixels("offset-pulled")[32, 32, ], c(255, 0, 0))
  # One number is factor and units.
  material3d(polygon_offset = 1)
  expect_identical(material3d("polygon_offset"), c(1, 1))
  expect_error(material3d(polygon_offset = c(1, NA)), "'polygon_offset'")
  expect_error(material3d(depth_mask = "no"), "'depth_mask'")
  expect_error(material3d(depth_test = "sometimes"), "'depth_test' must be one of")
})

test_that("text labels take depth_test", {
  local_flat_view()
  square(0.5, half = 0.9, col = "blue")
  text3d(0, 0, 0, "X", col = "white")
  hidden <- sum(colour_mask(snapshot_pixels("text-hidden"), c(255, 255, 255), tol = 60))
  pop3d()
  text3d(0, 0, 0, "X", col = "white", depth_test = "always")
  shown <- sum(colour_mask(snapshot_pixels("text-shown"), c(255, 255, 255), tol = 60))
  expect_identical(hidden, 0L)
  expect_gt(shown, 15)
})
