# rgl.abclines, rgl.planes and rgl.clipplanes: lines and planes drawn where
# they cross the bounding box of the other shapes, and clip planes that cut
# every shape.

cube_points <- function(r = 1) {
  rgl.points(c(-r, r), c(-r, r), c(-r, r), color = "black", lit = FALSE)
}

white <- function(img) colour_mask(img, c(255, 255, 255))

test_that("an abcline spans the bounding box exactly, follows it, and never enlarges it", {
  close_all()
  local_device(96, 96)
  rgl.viewpoint(phi = 0, fov = 0)
  cube_points()
  before <- rgl.scene()$bounds
  id <- rgl.abclines(0, 0.5, 0, a = 1, b = 0, c = 0, color = "white", lit = FALSE)
  expect_identical(rgl.scene()$bounds, before)
  expect_identical(rgl.ids()$type, c("points", "abclines"))
  expect_identical(rgl.ids()$id[2], id)
  line <- white(snapshot_pixels("abcline"))
  rgl.pop()
  rgl.lines(c(-1, 1), c(0.5, 0.5), c(0, 0), color = "white", lit = FALSE)
  segment <- white(snapshot_pixels("abcline-segment"))
  expect_gt(sum(line), 40)
  expect_identical(line, segment)
  rgl.pop()
  # Through a point off the axis and along a slanted direction: clipped to
  # the box all the same.
  rgl.abclines(5, 5, 0, a = 1, b = 1, c = 0, color = "white", lit = FALSE)
  diagonal <- white(snapshot_pixels("abcline-diagonal"))
  rgl.pop()
  rgl.lines(c(-1, 1), c(-1, 1), c(0, 0), color = "white", lit = FALSE)
  expect_identical(diagonal, white(snapshot_pixels("abcline-diagonal-segment")))
  rgl.pop()
  # A bigger shape: the line grows with the box; popped, it shrinks back.
  rgl.points(c(-3, 3), c(0, 0), c(0, 0), color = "black", lit = FALSE)
  expect_equal(rgl.scene()$bounds[1:2], c(-3, 3))
  rgl.lines(c(-3, 3), c(0, 0), c(0, 0), color = "white", lit = FALSE)
  wide_segment <- white(snapshot_pixels("wide-segment"))
  rgl.pop()
  rgl.abclines(0, 0, 0, a = 1, b = 0, c = 0, color = "white", lit = FALSE)
  expect_identical(white(snapshot_pixels("abcline-wide")), wide_segment)
  rgl.clear()
  cube_points()
  rgl.lines(c(-1, 1), c(0, 0), c(0, 0), color = "white", lit = FALSE)
  narrow_segment <- white(snapshot_pixels("narrow-segment"))
  # Shapes pushed and popped above the line: it follows the box each time.
  rgl.clear()
  cube_points()
  rgl.abclines(0, 0, 0, a = 1, b = 0, c = 0, color = "white", lit = FALSE)
  rgl.points(c(-3, 3), c(0, 0), c(0, 0), color = "black", lit = FALSE)
  expect_identical(white(snapshot_pixels("abcline-grown")), wide_segment)
  rgl.pop()
  expect_identical(white(snapshot_pixels("abcline-shrunk")), narrow_segment)
})

test_that("abclines recycle points and directions, colour per line, drop NA and zero directions", {
  close_all()
  local_device(64, 64)
  rgl.viewpoint(theta = 30, phi = 30, fov = 0)
  cube_points()
  rgl.abclines(0, 0, 0, a = diag(3), color = c("red", "green", "blue"), lit = FALSE)
  expect_identical(rgl.scene()$shapes$primitives[2], 3)
  img <- snapshot_pixels("abclines-axes")
  for (rgb in list(c(255, 0, 0), c(0, 255, 0), c(0, 0, 255))) {
    expect_gt(sum(colour_mask(img, rgb)), 10, label = toString(rgb))
  }
  # Three points, one direction: three parallel lines.
  rgl.clear()
  cube_points()
  rgl.abclines(c(-0.5, 0, 0.5), c(0, 0, 0), c(0, 0, 0), a = 0, b = 1, c = 0)
  expect_identical(rgl.scene()$shapes$primitives[2], 3)
  # Non-finite points or directions and zero directions are dropped.
  rgl.abclines(c(0, NA, 0, 0), 0, 0, a = c(1, 1, 0, Inf), b = 0, c = 0)
  s <- rgl.scene()
  expect_identical(s$shapes$primitives[3], 1)
  expect_identical(s$shapes$dropped[3], 3)
  # A line that misses the box draws nothing.
  rgl.clear()
  cube_points()
  rgl.abclines(0, 5, 0, a = 1, b = 0, c = 0, color = "white", lit = FALSE)
  expect_identical(sum(white(snapshot_pixels("abcline-misses"))), 0L)
  # Without other shapes there is no box: nothing to draw, no bounds.
  rgl.clear()
  rgl.abclines(0, 0, 0, a = 1, b = 0, c = 0, color = "white", lit = FALSE)
  expect_null(rgl.scene()$bounds)
  expect_identical(sum(white(snapshot_pixels("abcline-alone"))), 0L)
})

test_that("a plane fills its section of the box, front side along its normal", {
  close_all()
  local_device(64, 64)
  cube_points()
  rgl.viewpoint(phi = 90, fov = 0)  # from above
  before <- rgl.scene()$bounds
  rgl.planes(0, 1, 0, 0, color = "white", lit = FALSE)  # y = 0, normal up
  expect_identical(rgl.scene()$bounds, before)
  expect_identical(rgl.ids()$type[2], "planes")
  plane <- white(snapshot_pixels("plane-y0"))
  rgl.pop()
  rgl.quads(c(-1, 1, 1, -1), c(0, 0, 0, 0), c(1, 1, -1, -1), color = "white", lit = FALSE)
  quad <- white(snapshot_pixels("plane-quad"))
  expect_gt(sum(plane), 0.2 * 64^2)
  expect_identical(plane, quad)
  rgl.clear()
  cube_points()
  # The front faces the normal: culled from above, seen from below.
  rgl.planes(0, 1, 0, 0, color = "white", lit = FALSE, front = "cull")
  expect_identical(sum(white(snapshot_pixels("plane-front-culled"))), 0L)
  rgl.viewpoint(phi = -90, fov = 0)
  expect_gt(sum(white(snapshot_pixels("plane-from-below"))), 0.2 * 64^2)
})

test_that("an oblique plane cuts the cube in a hexagon; d shifts it; colours per plane", {
  close_all()
  local_device(96, 96)
  cube_points()
  # Looking along (1, 1, 1), the normal of x + y + z = 0.
  rgl.viewpoint(theta = 45, phi = asin(1 / sqrt(3)) * 180 / pi, fov = 0)
  rgl.planes(1, 1, 1, 0, color = "white", lit = FALSE)
  hexagon <- white(snapshot_pixels("plane-hexagon"))
  rgl.pop()
  h <- rbind(c(1, -1, 0), c(1, 0, -1), c(0, 1, -1), c(-1, 1, 0), c(-1, 0, 1), c(0, -1, 1))
  fan <- do.call(rbind, lapply(2:5, function(i) h[c(1, i, i + 1), ]))
  rgl.triangles(fan[, 1], fan[, 2], fan[, 3], color = "white", lit = FALSE, back = "fill")
  triangles <- white(snapshot_pixels("plane-hexagon-triangles"))
  expect_gt(sum(hexagon), 0.2 * 96^2)
  expect_lte(sum(xor(hexagon, triangles)), 4)
  # Two planes at d = 0 and d = -1.5 (x + y + z = 1.5: a triangle, smaller),
  # coloured in turn.
  rgl.clear()
  cube_points()
  rgl.planes(1, 1, 1, c(0, -1.5), color = c("red", "green"), lit = FALSE)
  expect_identical(rgl.scene()$shapes$primitives[2], 2)
  img <- snapshot_pixels("planes-two")
  red <- sum(colour_mask(img, c(255, 0, 0)))
  green <- sum(colour_mask(img, c(0, 255, 0)))
  expect_gt(green, 200)
  # The triangle (side 1.5 sqrt(2)) in front of the hexagon (side sqrt(2)):
  # areas 0.75^2 sqrt(3) * 2 = 1.95 and 3 sqrt(3) = 5.2, the hexagon partly hidden.
  expect_equal(green / (red + green), 1.95 / 5.2, tolerance = 0.1)
  # Zero normals and non-finite coefficients drop their plane.
  rgl.planes(c(0, 1), 0, 0, d = c(0, NA))
  expect_identical(rgl.scene()$shapes$dropped[3], 2)
  expect_identical(rgl.scene()$shapes$primitives[3], 0)
})

test_that("translucent lit planes blend over the scene", {
  close_all()
  local_device(64, 64)
  rgl.clear("lights")
  rgl.light(viewpoint.rel = TRUE, specular = "black")
  rgl.viewpoint(phi = 0, fov = 0)
  rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), rep(-1, 4), color = "blue", lit = FALSE)
  rgl.points(1, 1, 1, color = "black", lit = FALSE)
  rgl.planes(0, 0, 1, 0, color = "white", alpha = 0.5, specular = "black")
  s <- rgl.scene()
  expect_true(s$shapes$translucent[3])
  expect_true(s$pipeline$depth.peeling)
  # Lit from the front by the headlight: half white over blue.
  expect_equal(round(snapshot_pixels("plane-translucent")[32, 32, ]), c(128, 128, 255),
               tolerance = 0.03)
})

test_that("a clip plane removes the negative side of every shape and shrinks the bounds", {
  close_all()
  local_device(64, 64)
  s <- sphere_quads(12)
  rgl.quads(s$x, s$y, s$z, color = "red", lit = FALSE)
  rgl.spheres(0, 0, 0, radius = 0.5, color = "green", lit = FALSE)
  expect_identical(rgl.scene()$pipeline$sphere.imposters, 1)
  # From -x the red shell hides the green sphere inside it.
  rgl.viewpoint(theta = -90, phi = 0, fov = 0)
  whole <- snapshot_pixels("unclipped-side")
  expect_identical(sum(colour_mask(whole, c(0, 255, 0))), 0L)
  id <- rgl.clipplanes(1, 0, 0, 0)  # keeps x >= 0
  expect_identical(rgl.ids()$type, c("quads", "spheres", "clipplanes"))
  expect_identical(rgl.ids()$id[3], id)
  sc <- rgl.scene()
  expect_equal(sc$bounds, c(0, 1, -1, 1, -1, 1), tolerance = 1e-9)
  expect_identical(sc$pipeline$sphere.imposters, 0)  # meshes, which VTK clips
  # Cut open at x = 0: the green sphere's inside, within the red shell's.
  open <- snapshot_pixels("clipped-side")
  green <- colour_mask(open, c(0, 255, 0))
  red <- colour_mask(open, c(255, 0, 0))
  # (The view frames the kept half: the green disc is 10.7 pixels in radius,
  # the red ring around it 21.)
  expect_gt(sum(green), 0.07 * 64^2)
  expect_gt(sum(red), 0.2 * 64^2)
  expect_true(green[32, 32])
  # Shapes added after the clip plane are cut too: a segment from x = -1 to
  # 1 shows only its part from x = 0.
  rgl.viewpoint(phi = 0, fov = 0)
  rgl.lines(c(-1, 1), c(0.8, 0.8), c(0.8, 0.8), color = "white", lit = FALSE)
  cut <- white(snapshot_pixels("clipped-line"))
  rgl.pop()
  rgl.lines(c(0, 1), c(0.8, 0.8), c(0.8, 0.8), color = "white", lit = FALSE)
  half <- white(snapshot_pixels("half-line"))
  expect_gt(sum(half), 10)
  expect_lte(sum(xor(cut, half)), 1)
  # Popping the segment, then the clip plane: everything whole again.
  rgl.pop()
  rgl.pop()
  sc <- rgl.scene()
  expect_identical(sc$bounds, c(-1, 1, -1, 1, -1, 1))
  expect_identical(sc$pipeline$sphere.imposters, 1)
  rgl.viewpoint(theta = -90, phi = 0, fov = 0)
  expect_identical(snapshot_pixels("unclipped-again"), whole, ignore_attr = TRUE)
})

test_that("clip planes combine, and clip the box that planes and abclines span", {
  close_all()
  local_device(64, 64)
  rgl.viewpoint(phi = 0, fov = 0)
  cube_points()
  rgl.clipplanes(c(1, 0), c(0, 1), 0, d = c(0.5, 0.5))  # x >= -0.5, y >= -0.5
  expect_equal(rgl.scene()$bounds, c(-0.5, 1, -0.5, 1, -1, 1))
  rgl.planes(0, 0, 1, 0, color = "white", lit = FALSE)
  plane <- white(snapshot_pixels("clipped-plane"))
  rgl.pop()
  rgl.quads(c(-0.5, 1, 1, -0.5), c(-0.5, -0.5, 1, 1), rep(0, 4), color = "white", lit = FALSE)
  expect_lte(sum(xor(plane, white(snapshot_pixels("clipped-plane-quad")))), 4)
  # An oblique clip plane: the bounds of what is kept, exactly.
  rgl.clear()
  cube_points()
  rgl.clipplanes(-1, -1, -1, 1.5)  # x + y + z <= 1.5
  expect_equal(rgl.scene()$bounds, c(-1, 1, -1, 1, -1, 1))  # the cut corner only
  rgl.clipplanes(-1, -1, 0, -1)   # x + y <= -1
  expect_equal(rgl.scene()$bounds, c(-1, 0, -1, 0, -1, 1))
  # Everything clipped away: no bounds.
  rgl.clipplanes(1, 1, 0, 3)      # x + y >= -3: no effect
  rgl.clipplanes(1, 0, 0, -2)     # x >= 2: nothing left
  expect_null(rgl.scene()$bounds)
})

test_that("at most 6 clip planes; bad arguments are clear errors that change nothing", {
  close_all()
  local_device()
  rgl.points(0, 0, 0)
  rgl.clipplanes(1, 0, 0, d = 1:4)
  before <- rgl.scene()
  expect_error(rgl.clipplanes(1, 0, 0, d = 1:3), "at most 6 clip planes")
  expect_error(rgl.planes("a"), "'a' must be numeric, not character")
  expect_error(rgl.planes(1, 0, 0, d = "x"), "'d' must be a numeric vector")
  expect_error(rgl.planes(1, 0, 0, d = numeric()), "'d'")
  expect_error(rgl.planes(), "'a' must hold coordinates")
  expect_error(rgl.planes(1, 0, 0, colour = "red"), "unknown material argument 'colour'")
  expect_error(rgl.planes(1, 0, 0, alpha = 2), "'alpha'")
  expect_error(rgl.abclines(0, 0, 0), "'a' must hold coordinates")
  expect_error(rgl.abclines(0, 0, 0, a = "x", b = 0, c = 0), "'a' must be numeric")
  expect_error(rgl.abclines(0, 0, 0, a = 1i, b = 0, c = 0), "'a' must be numeric, not complex")
  expect_error(rgl.abclines(numeric(), numeric(), numeric(), 1, 0, 0),
               "'x' must hold at least one point")
  expect_error(rgl.abclines(0, 0, 0, a = 1, b = 0, c = 0, size = 0), "'size'")
  expect_error(rgl.clipplanes(1, 0, "0"), "'c' must be numeric")
  expect_error(rgl.clipplanes(1, 0, 0, d = NULL), "'d'")
  expect_identical(rgl.scene(), before)
})

test_that("abclines, planes and clipplanes open a device when none is open", {
  for (f in list(function() rgl.abclines(0, 0, 0, 1, 0, 0), function() rgl.planes(1, 0, 0),
                 function() rgl.clipplanes(1, 0, 0))) {
    close_all()
    expect_identical(rgl.cur(), 0L)
    id <- f()
    expect_gt(rgl.cur(), 0L)
    expect_identical(rgl.ids()$id, id)
  }
  close_all()
})

test_that("planes rebuilt for new bounds keep their place in the drawing order", {
  close_all()
  local_device(64, 64)
  rgl.quality(transparency = "fifo")  # translucent shapes blend in stack order
  rgl.viewpoint(phi = 0, fov = 0)
  cube_points()
  rgl.planes(0, 0, 1, 0, color = "red", alpha = 0.5, lit = FALSE)
  rgl.quads(c(-2, 2, 2, -2), c(-2, -2, 2, 2), rep(0.5, 4), color = "blue", alpha = 0.5,
            lit = FALSE)
  # The quad widened the box: the plane was drawn again, and still goes first
  # (blue over red).
  centre <- round(snapshot_pixels("fifo-order")[32, 32, ])
  expect_equal(centre, c(64, 0, 128), tolerance = 0.05)
})
