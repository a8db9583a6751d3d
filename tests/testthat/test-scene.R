test_that("a new device holds RGL's first viewpoint, a black background and one light", {
  close_all()
  rgl.open(width = 64, height = 64, offscreen = TRUE)
  on.exit(rgl.close())
  s <- rgl.scene()
  expect_identical(s$viewpoint[c("theta", "phi", "fov", "zoom")],
                   list(theta = 0, phi = 15, fov = 90, zoom = 1))  # RGL's first view
  expect_identical(s$background$color, c(0, 0, 0))
  expect_identical(nrow(s$lights), 1L)
  expect_identical(s$lights$theta, 0)
  expect_true(s$lights$viewpoint.rel)  # a headlight, as RGL shipped (SPEC 3)
  expect_identical(nrow(s$shapes), 0L)
  expect_null(s$bounds)
})

test_that("shapes stack up with ids, kinds, counts and the data bounds", {
  close_all()
  local_device()
  a <- rgl.points(1:3, c(0, 5, 2), c(-1, 0, 1))
  b <- rgl.triangles(c(0, 1, 0, 5, 6, 5), c(0, 0, 1, 0, 0, 1), c(0, 0, 0, 3, 3, 3))
  s <- rgl.scene()
  expect_identical(s$shapes$id, c(a, b))
  expect_identical(s$shapes$kind, c("points", "triangles"))
  expect_identical(s$shapes$vertices, c(3, 6))
  expect_identical(s$shapes$primitives, c(3, 2))
  expect_identical(s$bounds, c(0, 6, 0, 5, -1, 3))
  expect_identical(rgl.ids(), data.frame(id = c(a, b), type = c("points", "triangles")))
})

test_that("pop removes the top shape and the bounds are recomputed", {
  close_all()
  local_device()
  rgl.points(0, 0, 0)
  rgl.lines(c(10, 20), c(0, 0), c(0, 0))
  expect_identical(rgl.scene()$bounds, c(0, 20, 0, 0, 0, 0))
  expect_invisible(rgl.pop())
  s <- rgl.scene()
  expect_identical(s$shapes$kind, "points")
  expect_identical(s$bounds, c(0, 0, 0, 0, 0, 0))
  rgl.pop("shape")  # the thesis's singular works too
  expect_null(rgl.scene()$bounds)
  expect_warning(rgl.pop(), "stack is empty")
})

test_that("clear empties stacks by type; ids keep counting", {
  close_all()
  local_device()
  ids <- c(rgl.points(0, 0, 0), rgl.points(1, 1, 1), rgl.light(theta = 30))
  rgl.clear()
  s <- rgl.scene()
  expect_identical(nrow(s$shapes), 0L)
  expect_identical(nrow(s$lights), 2L)
  rgl.clear("lights")
  expect_identical(nrow(rgl.scene()$lights), 0L)
  expect_gt(rgl.points(0, 0, 0), max(ids))
  rgl.light()
  rgl.clear(c("shapes", "lights"))
  s <- rgl.scene()
  expect_identical(c(nrow(s$shapes), nrow(s$lights)), c(0L, 0L))
  expect_silent(rgl.clear())  # clearing an empty stack is fine
})

test_that("at most 8 lights: the 9th is an error that changes nothing", {
  close_all()
  local_device()
  for (i in 2:8) rgl.light(theta = i * 10)
  expect_identical(nrow(rgl.scene()$lights), 8L)
  before <- rgl.scene()
  expect_error(rgl.light(theta = 99), "at most 8 lights")
  expect_identical(rgl.scene(), before)
  rgl.pop("lights")
  expect_silent(rgl.light(theta = 99))
  expect_identical(tail(rgl.scene()$lights$theta, 1), 99)
})

test_that("rgl.light places its direction, clamps phi and checks colours", {
  close_all()
  local_device()
  expect_warning(id <- rgl.light(phi = 120), "'phi' = 120 is outside \\[-90, 90\\]")
  l <- rgl.scene()$lights
  expect_identical(l$phi[l$id == id], 90)
  expect_error(rgl.light(ambient = "nonsense"), "'ambient' contains an unknown colour")
  expect_error(rgl.light(diffuse = c("red", "blue")), "'diffuse' must be a single colour")
  expect_error(rgl.light(viewpoint.rel = NA), "'viewpoint.rel' must be TRUE or FALSE")
  expect_error(rgl.light(theta = NA), "'theta' must be a single finite number")
})

test_that("every function that needs a device opens one, as classic RGL did", {
  for (call in list(quote(rgl.clear()), quote(rgl.clear("lights")), quote(rgl.ids()),
                    quote(rgl.scene()), quote(rgl.pop("lights")))) {
    close_all()
    eval(call)
    expect_gt(rgl.cur(), 0L)
  }
  close_all()
  expect_warning(rgl.pop(), "stack is empty")
  expect_gt(rgl.cur(), 0L)
  close_all()
  id <- rgl.points(0, 0, 0)
  expect_gt(rgl.cur(), 0L)
  expect_identical(rgl.ids()$id, id)
  close_all()
})

test_that("classic type names: bboxdeco, all, viewpoint and material", {
  close_all()
  local_device(64, 64)
  rgl.points(0, 0, 0)
  rgl.bbox()
  rgl.clear(type = "bboxdeco")
  expect_null(rgl.scene()$bbox)
  rgl.bbox()
  rgl.light()
  rgl.clear("all")
  s <- rgl.scene()
  expect_equal(nrow(s$shapes), 0)
  expect_equal(nrow(s$lights), 0)
  expect_null(s$bbox)
  rgl.viewpoint(theta = 40, phi = 20)
  rgl.clear(c("viewpoint", "material"))
  expect_equal(rgl.scene()$viewpoint[c("theta", "phi", "fov")],
               list(theta = 0, phi = 15, fov = 60))
  rgl.points(0, 0, 0)
  expect_warning(rgl.pop("bboxdeco"), "no bbox")  # the shape stays
  expect_equal(nrow(rgl.ids()), 1)
  expect_error(rgl.pop("viewpoint"), "'type' must be one of")
})

test_that("unknown types for pop, clear and ids are clear errors", {
  close_all()
  local_device()
  expect_error(rgl.pop("shpes"),
               "'type' must be one of \"shapes\", \"lights\", \"bbox\", \"all\", not \"shpes\"")
  expect_error(rgl.clear(NA), "'type'")
  expect_error(rgl.ids(1), "'type'")
  expect_warning(rgl.pop("bbox"), "no bbox")
  expect_identical(rgl.ids("lights")$type, "light")
})

test_that("faces with differing sides take two actors, culled ones none", {
  close_all()
  local_device()
  rgl.triangles(tri_x, tri_y, tri_z)
  expect_identical(rgl.scene()$device$actors, 1)
  rgl.triangles(tri_x, tri_y, tri_z, front = "line", back = "fill")
  expect_identical(rgl.scene()$device$actors, 3)
  rgl.triangles(tri_x, tri_y, tri_z, front = "cull", back = "cull")
  expect_identical(rgl.scene()$device$actors, 3)
  rgl.clear()
  expect_identical(rgl.scene()$device$actors, 0)
})
