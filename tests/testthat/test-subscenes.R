# Subscenes (rgl 1.x): a tree of views in one window, objects by id.

lit_off <- function(...) list(lit = FALSE, ...)

test_that("a new device is one root subscene that the rgl.* calls act on", {
  close_all()
  local_device(64, 64)
  root <- rootSubscene()
  expect_identical(currentSubscene3d(), root)
  info <- subsceneInfo()
  expect_identical(info$id, root)
  expect_null(info$parent)
  expect_null(info$children)
  expect_identical(unname(info$pixels), c(0L, 0L, 64L, 64L))
  expect_identical(unname(info$embeddings), rep(c("replace", "inherit"), c(3, 1)))
  id <- rgl.points(1:3, 1:3, 1:3)
  expect_identical(ids3d()$id, id)
  s <- rgl.scene()
  expect_identical(s$subscene, root)
  expect_identical(s$viewpoint$userMatrix, diag(4))
  expect_identical(s$viewpoint$scale, c(1, 1, 1))
  expect_true(all(c("light", "background") %in% ids3d("all")$type))
})

test_that("mfrow3d(1, 2): two halves, each its own background, scene and view", {
  close_all()
  local_device(128, 64)
  cells <- mfrow3d(1, 2)
  expect_length(cells, 2)
  expect_identical(currentSubscene3d(), cells[[1]])
  expect_identical(unname(subsceneInfo(cells[1])$pixels), c(0L, 0L, 64L, 64L))
  expect_identical(unname(subsceneInfo(cells[2])$pixels), c(64L, 0L, 64L, 64L))
  rgl.bg(color = "#3366CC")
  rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), rep(0, 4), color = "red", lit = FALSE)
  expect_identical(next3d(), cells[[2]])
  rgl.bg(color = "#FFFF00")
  rgl.viewpoint(theta = 90, phi = 0)  # from +x, facing the triangle in the x = 0 plane
  rgl.triangles(c(0, 0, 0), c(-1, -1, 1), c(-1, 1, 0), color = "#00FF00", lit = FALSE)
  img <- snapshot_pixels("mfrow")
  left <- img[, 1:64, ]
  right <- img[, 65:128, ]
  # Each half: its background at the corners, its own shape in the middle.
  expect_equal(unname(img[2, 2, ]), c(0x33, 0x66, 0xCC), tolerance = 2 / 255)
  expect_equal(unname(img[2, 127, ]), c(255, 255, 0))
  expect_gt(share_of_colour(left, c(255, 0, 0)), 0.2)
  expect_identical(share_of_colour(right, c(255, 0, 0)), 0)
  expect_gt(share_of_colour(right, c(0, 255, 0)), 0.1)
  expect_identical(share_of_colour(left, c(0, 255, 0)), 0)
  # The viewpoint of the right half is its own: seen from +x the triangle
  # (in the x = 0 plane) faces the viewer; the left half still looks from +z.
  expect_identical(rgl.scene()$viewpoint$theta, 90)
  useSubscene3d(cells[1])
  expect_identical(rgl.scene()$viewpoint$theta, 0)
})

test_that("layout3d divides by widths and heights; cells count from the top left", {
  close_all()
  local_device(120, 80)
  cells <- layout3d(matrix(c(1, 1, 2, 3), 2, 2), widths = c(1, 2), heights = c(1, 3))
  expect_length(cells, 3)
  px <- lapply(cells, function(id) unname(subsceneInfo(id)$pixels))
  expect_identical(px[[1]], c(0L, 0L, 40L, 80L))   # column 1, both rows
  expect_identical(px[[2]], c(40L, 60L, 80L, 20L))  # column 2, top row
  expect_identical(px[[3]], c(40L, 0L, 80L, 60L))   # column 2, bottom row
  # A new layout without a parent replaces the old one.
  again <- mfrow3d(2, 1)
  expect_false(any(cells %in% ids3d("subscene", subscene = 0)$id))
  expect_setequal(ids3d("subscene", subscene = 0)$id, again)
})

test_that("objects are removed by id from every subscene; subscenes with their children", {
  close_all()
  local_device(64, 64)
  p <- rgl.points(0, 0, 0)
  child <- newSubscene3d(copyShapes = TRUE)
  expect_true(p %in% ids3d()$id)
  grandchild <- newSubscene3d()
  q <- rgl.spheres(0, 0, 0, 1)
  useSubscene3d(rootSubscene())
  pop3d(id = p)
  expect_false(p %in% ids3d(subscene = 0)$id)
  pop3d(id = child)
  expect_false(any(c(child, grandchild, q) %in% ids3d("all", subscene = 0)$id))
  expect_identical(currentSubscene3d(), rootSubscene())
  expect_warning(pop3d(id = q), "no shape or light")
})

test_that("addToSubscene3d, delFromSubscene3d and gc3d share objects without copying", {
  close_all()
  local_device(64, 64)
  s <- rgl.spheres(0, 0, 0, 1)
  child <- newSubscene3d()
  addToSubscene3d(s)
  expect_identical(ids3d()$id, s)
  expect_error(addToSubscene3d(s), "'ids'.*already")
  # One unknown id among good ones adds none of them.
  useSubscene3d(rootSubscene())
  q <- rgl.points(0, 0, 0)
  useSubscene3d(child)
  expect_error(addToSubscene3d(c(q, 9999)), "'ids'.*no object 9999")
  expect_identical(ids3d()$id, s)
  useSubscene3d(rootSubscene())
  pop3d(id = q)
  useSubscene3d(child)
  useSubscene3d(rootSubscene())
  delFromSubscene3d(s)
  expect_identical(nrow(ids3d()), 0L)
  expect_identical(ids3d(subscene = child)$id, s)
  delFromSubscene3d(s, subscene = child)
  expect_identical(gc3d(protect = s), 0L)
  addToSubscene3d(s)                  # kept by protect: can come back
  expect_identical(ids3d()$id, s)
  delFromSubscene3d(s)
  expect_identical(gc3d(), 1L)
  expect_error(addToSubscene3d(s), "no object")
})

test_that("bad subscene calls are clear errors that change nothing", {
  close_all()
  local_device(64, 64)
  before <- ids3d("all", subscene = 0)
  expect_error(newSubscene3d(viewport = "bogus"), "'viewport'")
  expect_error(newSubscene3d(mouseMode = "modify"), "'mouseMode'")
  expect_error(newSubscene3d(newviewport = c(0, 0, -1, 10)), "'newviewport'")
  expect_error(newSubscene3d(parent = 999), "'parent'.*999")
  expect_error(useSubscene3d(999), "'subscene'")
  expect_error(useSubscene3d("a"), "'subscene'")
  expect_error(subsceneInfo(999), "'id'")
  expect_error(subsceneInfo(embeddings = c("inherit", "inherit", "inherit", "modify")),
               "'embeddings'")
  expect_error(ids3d("nonsense"), "'type'")
  expect_error(ids3d(tags = NA), "'tags'")
  expect_error(mfrow3d(0, 2), "'nr'")
  expect_error(layout3d(matrix(c(1, 3), 1)), "'mat'")
  expect_error(layout3d(matrix(2e9)), "'mat' asks for 2000000000 cells")
  expect_error(mfrow3d(1e5, 1e5), "'nr'")
  expect_error(pop3d(type = "subscene"), "root")
  expect_identical(ids3d("all", subscene = 0), before)
  expect_identical(currentSubscene3d(), rootSubscene())
})

test_that("a viewport far outside the window stays representable and renders", {
  close_all()
  local_device(64, 64)
  newSubscene3d(newviewport = c(-1e308, 1e300, 1e308, 1e308))
  rgl.points(0, 0, 0)
  px <- subsceneInfo()$pixels
  expect_false(anyNA(px))
  expect_true(all(abs(px) <= 2^29))
  img <- snapshot_pixels("huge-viewport")
  expect_identical(dim(img)[1:2], c(64L, 64L))
})

test_that("an inherited viewpoint is the parent's: changing it in the child turns both", {
  close_all()
  local_device(64, 64)
  child <- newSubscene3d(viewport = "inherit", projection = "inherit", model = "inherit")
  rgl.viewpoint(theta = 30, phi = 10, fov = 40)
  useSubscene3d(rootSubscene())
  v <- rgl.scene()$viewpoint
  expect_identical(c(v$theta, v$phi, v$fov), c(30, 10, 40))
  # A child that replaces its model keeps the orbit to itself.
  own <- newSubscene3d(viewport = "inherit", projection = "inherit")
  rgl.viewpoint(theta = 70)
  useSubscene3d(rootSubscene())
  expect_identical(rgl.scene()$viewpoint$theta, 30)
})

test_that("a child without a background draws over its parent; with one it clears", {
  close_all()
  local_device(64, 64)
  rgl.bg(color = "white")
  rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), rep(-0.5, 4), color = "red", lit = FALSE)
  newSubscene3d(newviewport = c(0, 0, 32, 64))
  rgl.quads(c(-0.2, 0.2, 0.2, -0.2), c(-1, -1, 1, 1), rep(0, 4), color = "blue", lit = FALSE)
  img <- snapshot_pixels("overlay")
  # The parent's red shows through the child's half around its blue bar.
  expect_gt(share_of_colour(img[, 1:32, ], c(255, 0, 0)), 0.05)
  expect_gt(share_of_colour(img[, 1:32, ], c(0, 0, 255)), 0.02)
  rgl.bg(color = "black")
  img <- snapshot_pixels("overlay-bg")
  expect_identical(share_of_colour(img[, 1:32, ], c(255, 0, 0)), 0)
  expect_gt(share_of_colour(img[, 33:64, ], c(255, 0, 0)), 0.05)
})

test_that("drags go to the subscene under the pointer; VTK's styles write back", {
  skip_if_not(nzchar(Sys.which("xdotool")), "xdotool is not installed")
  user <- local_user_display()
  drag_code <- c(xdotool_drag_code(),
                 "wait <- function() for (i in 1:30) { Sys.sleep(0.05); rgl.cur() }")
  res <- run_r(c(
    "rgl.open(400, 200, offscreen = FALSE)",
    "cells <- mfrow3d(1, 2)",
    "rgl.points(rnorm(50), rnorm(50), rnorm(50))", "next3d()",
    "rgl.points(rnorm(50), rnorm(50), rnorm(50))",
    drag_code,
    "drag(1, c(250, 100), c(310, 100)); wait()",  # 60 px in the right half
    "th <- sapply(cells, function(i) { useSubscene3d(i); rgl.scene()$viewpoint$theta })",
    "cat('theta', th, '\\n')"
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  # The right half (200 px wide window-drag scale: 400) turned; the left did not.
  expect_match(res$output, "theta 0 -27", info = res$output)

  res <- run_r(c(
    "rgl.open(300, 300, offscreen = FALSE, interactor = 'trackball')",
    "rgl.points(rnorm(50), rnorm(50), rnorm(50))",
    "before <- rgl.projection()$model",
    drag_code,
    "drag(1, c(100, 150), c(180, 150)); wait()",
    "after <- rgl.projection()$model",
    "cam <- rglvtk:::rglvtk_test_vtk_camera()$model",
    "cat('moved', max(abs(after - before)) > 0.1, '\\n')",
    "cat('agree', max(abs(cam - after)) < 1e-6, '\\n')"
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  # The model's projection moved with VTK's trackball, and equals VTK's camera.
  expect_match(res$output, "moved TRUE", info = res$output)
  expect_match(res$output, "agree TRUE", info = res$output)
})

test_that("rgl.postscript() draws every subscene in its viewport", {
  skip_if_not(nzchar(Sys.which("pdftoppm")), "pdftoppm (poppler-utils) is not installed")
  close_all()
  local_device(128, 64)
  mfrow3d(1, 2)
  rgl.bg(color = "white")
  rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), rep(0, 4), color = "red", lit = FALSE)
  next3d()
  rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), rep(0, 4), color = "blue", lit = FALSE)
  pdf <- tempfile(fileext = ".pdf")
  rgl.postscript(pdf, fmt = "pdf")
  img <- rasterise_pdf(pdf)
  half <- ncol(img) / 2
  is_red <- img[, , 1] > 200 & img[, , 2] < 60 & img[, , 3] < 60
  is_blue <- img[, , 3] > 200 & img[, , 1] < 60 & img[, , 2] < 60
  expect_gt(mean(is_red[, 1:half]), 0.1)
  expect_identical(sum(is_red[, -(1:half)]), 0L)
  expect_gt(mean(is_blue[, -(1:half)]), 0.1)
  expect_identical(sum(is_blue[, 1:half]), 0L)
})

test_that("making subscenes costs the same for the first and the thousandth", {
  # Each new subscene synced every subscene's renderer and copied the whole
  # scene: 2000 siblings took 46 s, 3000 nested did not end in 300 s.
  # Doubling n must about double the time (least of 3 runs against noise).
  make <- function(n, nested) {
    close_all()
    local_device(64, 64)
    root <- rootSubscene()
    system.time(for (i in seq_len(n)) {
      if (nested) newSubscene3d() else newSubscene3d(parent = root)
    })[["elapsed"]]
  }
  for (nested in c(FALSE, TRUE)) {
    t1 <- min(replicate(3, make(300, nested)))
    t2 <- min(replicate(3, make(600, nested)))
    expect_lt(t2, 2.5 * t1 + 0.3, label = sprintf("%s: 600 took %.2f s, 300 %.2f s",
                                                   if (nested) "nested" else "siblings", t2, t1))
  }
  # The subscenes made that way are all there and drawn.
  close_all()
  local_device(64, 64)
  root <- rootSubscene()
  kids <- vapply(1:50, function(i) newSubscene3d(parent = root), 0)
  useSubscene3d(root)
  deep <- replicate(20, newSubscene3d())
  expect_setequal(subsceneInfo(root)$children, c(kids, deep[1]))
  expect_identical(subsceneInfo(deep[20])$parent, deep[19])
  expect_true(length(ids3d("lights", subscene = deep[20])$id) > 0)
  expect_identical(dim(rgl.pixels()), c(64L, 64L, 3L))
  close_all()
})
