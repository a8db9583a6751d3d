# rgl.sprites: squares parallel to the screen, of side `radius` (classic
# RGL's meaning), facing the viewer from every direction.

# Points at the corners of [-1, 1]^3 fix the framing, so that scenes with
# different shapes are drawn from the same camera.
frame_cube <- function() {
  rgl.points(c(-1, 1), c(-1, 1), c(-1, 1), color = "black", lit = FALSE)
}

test_that("a sprite of radius 1 is the 1 x 1 square a quad facing the viewer draws", {
  close_all()
  local_device(64, 64)
  rgl.viewpoint(phi = 0, fov = 0)
  frame_cube()
  id <- rgl.sprites(0, 0, 0, color = "red", lit = FALSE)
  expect_identical(rgl.ids()$type, c("points", "sprites"))
  expect_identical(rgl.ids()$id[2], id)
  sprite <- snapshot_pixels("sprite-square")
  rgl.pop()
  rgl.quads(c(-0.5, 0.5, 0.5, -0.5), c(-0.5, -0.5, 0.5, 0.5), rep(0, 4), color = "red",
            lit = FALSE)
  quad <- snapshot_pixels("quad-square")
  red <- colour_mask(sprite, c(255, 0, 0))
  expect_gt(sum(red), 100)
  expect_identical(red, colour_mask(quad, c(255, 0, 0)))
})

test_that("sprites turn to face the viewer and shrink with distance in perspective", {
  close_all()
  local_device(96, 96)
  frame_cube()
  rgl.viewpoint(theta = 0, phi = 0, fov = 0)
  rgl.sprites(0, 0, 0, radius = 1, color = "white", lit = FALSE)
  ahead <- colour_mask(snapshot_pixels("sprite-ahead"), c(255, 255, 255))
  # Seen from anywhere, the same square: as many pixels, in a full
  # axis-aligned block (rows and columns of the same span).
  for (view in list(c(60, 40), c(-135, -70), c(200, 89))) {
    rgl.viewpoint(theta = view[1], phi = view[2], fov = 0)
    turned <- colour_mask(snapshot_pixels("sprite-turned"), c(255, 255, 255))
    expect_equal(sum(turned), sum(ahead), tolerance = 0.08, label = toString(view))
    rows <- which(rowSums(turned) > 0)
    cols <- which(colSums(turned) > 0)
    # (A framing point in front may hide a pixel.)
    expect_gte(sum(turned), length(rows) * length(cols) - 2, label = toString(view))
  }
  # Perspective: the nearer of two equal sprites is larger.
  rgl.clear()
  frame_cube()
  rgl.viewpoint(theta = 0, phi = 0, fov = 60)
  rgl.sprites(c(-0.5, 0.5), c(0, 0), c(1, -1), radius = 0.5, color = c("red", "green"),
              lit = FALSE)
  img <- snapshot_pixels("sprite-depth")
  expect_gt(sum(colour_mask(img, c(255, 0, 0))), 1.5 * sum(colour_mask(img, c(0, 255, 0))))
})

test_that("radius, colour and alpha recycle per sprite; non-finite sprites are dropped", {
  close_all()
  local_device(256, 128)
  rgl.viewpoint(phi = 0, fov = 0)
  rgl.sprites(c(-3, -1, 1, 3, NA, 5), rep(0, 6), rep(0, 6), radius = c(1, 0.5),
              color = c("red", "blue"), lit = FALSE)
  s <- rgl.scene()
  expect_identical(s$shapes$kind, "sprites")
  expect_identical(s$shapes$primitives, 5)
  expect_identical(s$shapes$dropped, 1)
  expect_identical(s$shapes$vertices, 20)
  # Bounds hold every square however it turns: centre +- radius / sqrt(2).
  h <- 1 / sqrt(2)
  expect_equal(s$bounds, c(-3 - h, 5 + h / 2, -h, h, -h, h))
  img <- snapshot_pixels("sprites-recycled")
  # Radius and colour recycle by the sprite's place in the data: red ones
  # (side 1) at x = -3 and 1, blue ones (side 0.5) at x = -1, 3 and 5.
  runs <- function(rgb) {
    r <- rle(colour_mask(img, rgb)[64, ])
    r$lengths[r$values]
  }
  red <- runs(c(255, 0, 0))
  blue <- runs(c(0, 0, 255))
  expect_length(red, 2)
  expect_length(blue, 3)
  expect_equal(mean(red) / mean(blue), 2, tolerance = 0.1)
  expect_lt(which(colour_mask(img, c(255, 0, 0))[64, ])[1],
            which(colour_mask(img, c(0, 0, 255))[64, ])[1])
  rgl.clear()
  rgl.sprites(c(-1, 1), c(0, 0), c(0, 0), color = "white", alpha = c(1, 0.5), lit = FALSE)
  expect_true(rgl.scene()$shapes$translucent)
  img <- snapshot_pixels("sprites-alpha")
  expect_gt(sum(colour_mask(img, c(255, 255, 255))), 100)
  expect_gt(sum(colour_mask(img, c(128, 128, 128), tol = 2)), 100)
  rgl.pop()
  expect_identical(nrow(rgl.ids()), 0L)
})

test_that("translucent particle sprites blend the same in either order", {
  close_all()
  local_device(64, 64)
  particle <- system.file("textures", "particle.png", package = "rglvtk")
  expect_true(file.exists(particle))
  rgl.viewpoint(phi = 0, fov = 0)
  frame_cube()
  near <- function() rgl.sprites(0.2, 0, 0.5, radius = 1.5, color = "red", alpha = 0.7,
                                 lit = FALSE, texture = particle, textype = "alpha")
  far <- function() rgl.sprites(-0.2, 0, -0.5, radius = 1.5, color = "blue", alpha = 0.7,
                                lit = FALSE, texture = particle, textype = "alpha")
  near()
  far()
  expect_true(rgl.scene()$pipeline$depth.peeling)
  one <- snapshot_pixels("particles-near-first")
  rgl.pop()
  rgl.pop()
  far()
  near()
  other <- snapshot_pixels("particles-far-first")
  expect_lt(max(abs(one - other)), 3)
  # Soft discs: bright at the middle, fading out towards the square's edge.
  expect_gt(one[32, 32, 1], 80)
  expect_gt(one[32, 32, 3], 10)
  expect_lt(max(one[32, 2:5, ]), 10)
  expect_gt(length(unique(round(one[32, , 1]))), 10)
})

test_that("one set of translucent sprites is sorted back to front: as exact as peeling", {
  close_all()
  local_device(96, 96)
  particle <- system.file("textures", "particle.png", package = "rglvtk")
  set.seed(7)
  n <- 60
  rgl.spheres(0, 0, 0, radius = 0.4, color = "grey60", lit = FALSE)
  rgl.sprites(rnorm(n), rnorm(n), rnorm(n), radius = 0.8, color = rainbow(n), alpha = 0.6,
              lit = FALSE, texture = particle, textype = "alpha")
  p <- rgl.scene()$pipeline
  expect_true(p$ordered.sprites)
  expect_false(p$ordered.surface)
  expect_false(p$depth.peeling)
  rgl.quality(peels = 100)
  differs <- function(a, b) mean(apply(abs(a - b), c(1, 2), max) > 3)
  for (v in list(c(0, 15, 60), c(140, -40, 60), c(250, 70, 0))) {
    label <- paste(v, collapse = "/")
    rgl.viewpoint(theta = v[1], phi = v[2], fov = v[3])
    sorted <- snapshot_pixels("sprites-sorted")
    # A second translucent shape (invisible) makes the scene depth-peeled.
    rgl.points(0, 0, 0, alpha = 0)
    expect_true(rgl.scene()$pipeline$depth.peeling, label = label)
    peeled <- snapshot_pixels("sprites-peeled")
    rgl.quality(transparency = "fifo")
    stacked <- snapshot_pixels("sprites-stack-order")
    rgl.quality(transparency = "peel")
    rgl.pop()
    expect_lt(differs(sorted, peeled), 0.003, label = paste("sorted vs peeled at", label))
    expect_gt(differs(stacked, peeled), 0.01, label = paste("data order vs peeled at", label))
  }
})

test_that("lit sprites face the headlight from any view; outlines follow the turn", {
  close_all()
  local_device(64, 64)
  frame_cube()
  rgl.clear("lights")
  rgl.light(viewpoint.rel = TRUE, specular = "black")  # a headlight
  rgl.sprites(0, 0, 0, radius = 1.2, color = "white", specular = "black")
  lit_colour <- function(theta, phi) {
    rgl.viewpoint(theta = theta, phi = phi, fov = 0)
    img <- snapshot_pixels("sprite-lit")
    inside <- img[, , 1] > 5
    expect_gt(sum(inside), 200)
    mean(img[, , 1][inside])
  }
  ahead <- lit_colour(0, 0)
  expect_gt(ahead, 200)  # the normal points at the headlight: fully lit
  expect_equal(lit_colour(120, -50), ahead, tolerance = 0.05)
  # One-sided outlines: the sprite's front faces the viewer.
  rgl.clear()
  frame_cube()
  rgl.sprites(0, 0, 0, radius = 1.2, color = "white", lit = FALSE, front = "line",
              back = "cull")
  rgl.viewpoint(theta = 70, phi = 30, fov = 0)
  img <- snapshot_pixels("sprite-outline")
  expect_gt(count_not(img), 40)
  expect_identical(img[32, 32, ], c(0, 0, 0))
})

test_that("bad sprite arguments are clear errors and leave the scene unchanged", {
  close_all()
  local_device()
  rgl.points(0, 0, 0)
  before <- rgl.scene()
  expect_error(rgl.sprites(0, 0, 0, radius = -1), "'radius' must be >= 0")
  expect_error(rgl.sprites(0, 0, 0, radius = "big"), "'radius' must be numbers >= 0")
  expect_error(rgl.sprites(0, 0, 0, radius = numeric()), "'radius'")
  expect_error(rgl.sprites("a", 0, 0), "'x' must be numeric")
  expect_error(rgl.sprites(1:2, 1:3, 1:2), "lengths differ")
  expect_error(rgl.sprites(0, 0, 0, colour = "red"), "unknown material argument 'colour'")
  expect_error(rgl.sprites(0, 0, 0, texture = "/no/such.png"), "'texture' names no file")
  not_png <- tempfile(fileext = ".png")
  writeLines("text", not_png)
  expect_error(rgl.sprites(0, 0, 0, texture = not_png), "is not a PNG file")
  expect_identical(rgl.scene(), before)
  # NA radius drops the sprite, as NA coordinates do.
  rgl.sprites(c(0, 1), c(0, 1), c(0, 1), radius = c(NA, 1))
  expect_identical(rgl.scene()$shapes$primitives[2], 1)
})

test_that("rgl.sprites opens a device when none is open", {
  close_all()
  withr::defer(close_all())
  expect_identical(rgl.cur(), 0L)
  id <- rgl.sprites(0, 0, 0)
  expect_gt(rgl.cur(), 0L)
  expect_identical(rgl.ids()$id, id)
})

# --- rgl's 3D sprites: sprites3d(shapes = ) -------------------------------------------

local_device3d <- function(size = 128, env = parent.frame()) {
  close_all()
  id <- open3d(windowRect = c(0, 0, size, size), offscreen = TRUE)
  withr::defer(if (id %in% rglvtk:::rglvtk_device_ids()) {
    rgl.set(id)
    rgl.close()
  }, envir = env)
  id
}

red_mask <- function(img) img[, , 1] > 100 & img[, , 2] < 60 & img[, , 3] < 60

test_that("3D sprites take their shapes off the scene and draw one copy per centre", {
  local_device3d()
  points3d(c(-3, 3), c(-3, 3), c(-3, 3))
  cube <- shade3d(cube3d(), col = "red")
  expect_true(cube %in% ids3d()$id)
  before <- par3d("bbox")
  id <- sprites3d(c(-1, 1), c(0, 0), c(0, 0), radius = 0.4, shapes = cube)
  ids <- ids3d()
  expect_false(cube %in% ids$id)
  expect_identical(ids$type[ids$id == id], "sprites")
  s <- rgl.scene()$shapes
  expect_identical(s$primitives[s$id == id], 2)
  # rgl's bounds: each centre +- radius / sqrt(2); the points still frame the view.
  expect_equal(par3d("bbox"), before)
  # Two red squares (the cube seen from the front, as r3dDefaults' user matrix turns it).
  img <- snapshot_pixels("sprites3d-two")
  red <- red_mask(img)
  expect_gt(sum(red), 100)
  cols <- which(colSums(red) > 0)
  expect_gt(max(diff(cols)), 5)  # two separate copies, left and right
  # The copies' size follows radius (areas by its square).
  pop3d()
  cube <- shade3d(cube3d(), col = "red")
  sprites3d(c(-1, 1), c(0, 0), c(0, 0), radius = 0.8, shapes = cube)
  bigger <- sum(red_mask(snapshot_pixels("sprites3d-bigger")))
  expect_equal(bigger / sum(red), 4, tolerance = 0.15)
})

test_that("3D sprites keep facing the viewer as the scene turns, unless rotating", {
  local_device3d()
  points3d(c(-2, 2), c(-2, 2), c(-2, 2), col = "white")
  silhouette <- function(rotating) {
    clear3d()
    points3d(c(-2, 2), c(-2, 2), c(-2, 2), col = "white")
    shape <- shade3d(tetrahedron3d(), col = "red", lit = FALSE)
    sprites3d(0, 0, 0, shapes = shape, rotating = rotating)
    out <- list()
    for (theta in c(0, 50, 140)) {
      view3d(theta = theta, phi = 20, fov = 0)
      out[[length(out) + 1]] <- red_mask(snapshot_pixels("sprites3d-turn"))
    }
    out
  }
  fixed <- silhouette(FALSE)
  expect_gt(sum(fixed[[1]]), 200)
  # The same silhouette from every view (but for a pixel of rounding at its edge).
  changed <- function(a, b) sum(xor(a, b)) / sum(b)
  for (k in 2:3) expect_lt(changed(fixed[[k]], fixed[[1]]), 0.02, label = paste("view", k))
  turning <- silhouette(TRUE)
  expect_gt(changed(turning[[2]], turning[[1]]), 0.1)
  expect_gt(changed(turning[[3]], turning[[1]]), 0.1)
})

test_that("adj and pos move the copies; fixedSize keeps their size on the screen", {
  local_device3d()
  centre <- function(...) {
    clear3d()
    points3d(c(-3, 3), c(-3, 3), c(-3, 3), col = "white")
    shape <- shade3d(cube3d(), col = "red", lit = FALSE)
    sprites3d(0, 0, 0, radius = 0.5, shapes = shape, userMatrix = diag(4), ...)
    img <- snapshot_pixels("sprites3d-adj")
    m <- which(red_mask(img), arr.ind = TRUE)
    c(x = mean(m[, "col"]), y = mean(m[, "row"]), n = nrow(m))
  }
  view3d(0, 0, fov = 0)
  mid <- centre()
  right <- centre(pos = 4)
  left <- centre(adj = 1)
  above <- centre(pos = 3, offset = 0)
  expect_gt(right[["x"]] - mid[["x"]], 5)
  expect_lt(left[["x"]] - mid[["x"]], -5)
  expect_lt(above[["y"]] - mid[["y"]], -5)   # image rows count down
  expect_equal(above[["x"]], mid[["x"]], tolerance = 0.02)
  # adj = 1 moves the unit cube (side 2) by one side: radius * 2 data units.
  expect_equal(left[["n"]], mid[["n"]], tolerance = 0.05)
  # fixedSize: 27 pixels per unit of the shape's coordinates times 2 radius,
  # whatever the zoom; without it the copies grow with the zoom.
  small <- centre(fixedSize = TRUE)
  par3d(zoom = 0.5)
  zoomed <- centre(fixedSize = TRUE)
  grown <- centre()
  expect_equal(zoomed[["n"]], small[["n"]], tolerance = 0.05)
  expect_equal(sqrt(small[["n"]]), 27, tolerance = 0.1)
  expect_gt(grown[["n"]], 3 * mid[["n"]])
})

test_that("fixed-size squares are 27 * radius pixels a side, near and far, at any zoom", {
  local_device3d()
  points3d(c(-3, 3), c(-3, 3), c(-3, 3), col = "white")
  view3d(0, 0, fov = 60)
  square <- function(z, ...) {
    id <- sprites3d(0, 0, z, radius = 1, col = "red", lit = FALSE, ...)
    on.exit(pop3d(id = id))
    m <- which(red_mask(snapshot_pixels("sprites-fixed")), arr.ind = TRUE)
    c(w = diff(range(m[, "col"])) + 1, h = diff(range(m[, "row"])) + 1, n = nrow(m))
  }
  near <- square(2, fixedSize = TRUE)
  far <- square(-2, fixedSize = TRUE)
  expect_equal(unname(near[c("w", "h")]), c(27, 27), tolerance = 1 / 27)
  expect_equal(far, near)
  # Without fixedSize a square of side 1 shrinks with distance...
  expect_gt(square(2)[["n"]], 1.5 * square(-2)[["n"]])
  # ... and grows with the zoom; a fixed one keeps its size.
  par3d(zoom = 0.5)
  expect_equal(square(2, fixedSize = TRUE), near)
  # adj moves it by half its side per 0.5.
  view3d(0, 0, fov = 0)
  pixels <- function(...) {
    id <- sprites3d(0, 0, 2, radius = 1, col = "red", lit = FALSE, fixedSize = TRUE, ...)
    on.exit(pop3d(id = id))
    which(red_mask(snapshot_pixels("sprites-fixed")), arr.ind = TRUE)
  }
  centred <- pixels()
  moved <- pixels(adj = c(0, 0.5))
  expect_equal(mean(moved[, "col"]) - mean(centred[, "col"]), 13.5, tolerance = 0.1)
})

test_that("bad 3D sprite arguments are errors naming them, the scene unchanged", {
  local_device3d(64)
  tri <- triangles3d(c(0, 1, 0), c(0, 0, 1), c(0, 0, 0), col = "red")
  txt <- text3d(0, 0, 0, "a")
  before <- rgl.scene()
  expect_error(sprites3d(0, 0, 0, shapes = 999), "'shapes' must be ids of shapes")
  expect_error(sprites3d(0, 0, 0, shapes = "a"), "'shapes'")
  expect_error(sprites3d(0, 0, 0, shapes = txt), "'shapes' must be points, lines")
  expect_error(sprites3d(0, 0, 0, shapes = tri, userMatrix = diag(3)), "'userMatrix'")
  expect_error(sprites3d(0, 0, 0, shapes = tri, pos = 7), "'pos'")
  expect_error(sprites3d(0, 0, 0, shapes = tri, adj = NA), "'adj'")
  expect_error(sprites3d(0, 0, 0, shapes = tri, fixedSize = NA), "'fixedSize'")
  expect_error(sprites3d(0, 0, 0, shapes = tri, radius = -1), "'radius'")
  expect_error(sprites3d(0, 0, 0, fixedSize = "yes"), "'fixedSize'")
  expect_error(sprites3d(0, 0, 0, pos = 0.5), "'pos'")
  expect_identical(rgl.scene(), before)
  # NA centres are dropped, as for squares.
  id <- sprites3d(c(0, NA), c(0, 0), c(0, 0), shapes = tri)
  s <- rgl.scene()$shapes
  expect_identical(s$primitives[s$id == id], 1)
  expect_identical(s$dropped[s$id == id], 1)
})

test_that("arrow3d(spriteOrigin = ) draws the arrow as 3D sprites at every origin", {
  local_device3d()
  points3d(c(-2, 2), c(-2, 2), c(-2, 2), col = "white")
  id <- arrow3d(spriteOrigin = rbind(c(-1, 0, 0), c(1, 0, 0)), col = "red", lit = FALSE)
  ids <- ids3d()
  expect_identical(ids$type[ids$id == id], "sprites")
  expect_identical(sum(ids$type != "points"), 1L)
  img <- snapshot_pixels("arrow3d-sprites")
  red <- red_mask(img)
  expect_gt(sum(red), 100)
  # Two arrows, one on each side of the middle.
  expect_gt(sum(red[, 1:60]), 20)
  expect_gt(sum(red[, 69:128]), 20)
  view3d(theta = 90, phi = 30)
  expect_equal(sum(red_mask(snapshot_pixels("arrow3d-sprites-turned"))), sum(red),
               tolerance = 0.1)
})

test_that("1e3 3D sprites of a sphere mesh render in well under a second per view", {
  local_device3d(256)
  set.seed(3)
  shape <- shade3d(addNormals(subdivision3d(icosahedron3d(), 2)), col = "orange")
  sprites3d(rnorm(1000), rnorm(1000), rnorm(1000), radius = 0.05, shapes = shape)
  snapshot_pixels("sprites3d-many")
  took <- system.time(for (theta in seq(10, 90, by = 20)) {
    view3d(theta = theta, phi = 20)
    rgl.snapshot(tempfile(fileext = ".png"))
  })[["elapsed"]] / 5
  expect_lt(took, 1)
})

test_that("squares take adj, pos and rotating as rgl's sprites3d() does", {
  local_device3d()
  view3d(0, 0, fov = 0)
  where <- function(...) {
    clear3d()
    points3d(c(-3, 3), c(-3, 3), c(-3, 3), col = "white")
    sprites3d(0, 0, 0, radius = 1, col = "red", lit = FALSE, ...)
    m <- which(red_mask(snapshot_pixels("square-placed")), arr.ind = TRUE)
    c(x = mean(m[, "col"]), y = mean(m[, "row"]), n = nrow(m))
  }
  mid <- where()
  side <- sqrt(mid[["n"]])
  # adj = 0: the square to the right of the point (its left edge on it).
  right <- where(adj = 0)
  expect_equal(right[["x"]] - mid[["x"]], side / 2, tolerance = 0.1)
  expect_equal(right[["y"]], mid[["y"]], tolerance = 0.01)
  # pos = 1: below, offset 0.25 of the side further.
  below <- where(pos = 1)
  expect_equal(below[["y"]] - mid[["y"]], 0.75 * side, tolerance = 0.1)
  above <- where(pos = 3, offset = 0)
  expect_equal(above[["y"]] - mid[["y"]], -side / 2, tolerance = 0.1)
  # rotating: the square lies in the x-y plane, seen edge-on from the side.
  view3d(90, 0, fov = 0)
  facing <- where()
  flat <- where(rotating = TRUE)
  expect_equal(facing[["n"]], mid[["n"]], tolerance = 0.05)
  expect_lt(flat[["n"]], 0.2 * mid[["n"]])
})
