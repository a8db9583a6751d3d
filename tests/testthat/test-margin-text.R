# rgl 1.x's margin text placed for every view (model/MarginText.h): floating labels move
# with the edges bbox3d() puts its ticks on when the view turns, fixed ones keep their
# edge; both follow the data's box. Pictures of the same scenes drawn by rgl 1.0.1 are
# compared in test-3d-pictures.R (threed/floating-*.R).

margin_scene <- function(turn_first, floating = TRUE, text = TRUE) {
  id <- open3d(windowRect = c(0, 0, 160, 160), offscreen = TRUE)
  points3d(c(0, 2), c(0, 1), c(0, 3), size = 4, color = "grey")
  bbox3d(color = c("white", "black"), xat = numeric(), yat = numeric(), zat = numeric())
  if (turn_first) view3d(theta = 130, phi = 25)
  label <- if (text) mtext3d("MMMM", "x", line = 2, floating = floating, color = "red")
  if (!turn_first) view3d(theta = 130, phi = 25)
  list(id = id, label = label)
}

# A label fixed at `p`, not counted in the box (as margin text is not).
plain_label <- function(p) {
  old <- par3d(ignoreExtent = TRUE)
  on.exit(par3d(old))
  text3d(p[1], p[2], p[3], "MMMM", color = "red")
}

# The centre of the red pixels, in pixels from the top left.
red_centre <- function(img) {
  red <- img[, , 1] > 200 & img[, , 2] < 90 & img[, , 3] < 90
  expect_gt(sum(red), 20)
  c(mean(col(red)[red]), mean(row(red)[red]))
}

test_that("floating text drawn before a turn sits where text drawn after it does", {
  before <- margin_scene(turn_first = FALSE)
  first_anchor <- as.vector(rglvtk:::rglvtk_shape_vertices(before$label))
  moved <- red_centre(snapshot_pixels("margin-moved"))
  close3d(before$id)
  after <- margin_scene(turn_first = TRUE)
  drawn_after <- red_centre(snapshot_pixels("margin-after"))
  close3d(after$id)
  expect_lt(max(abs(moved - drawn_after)), 0.5)
  # A label left at the anchor of the first view would be far from there.
  stale <- margin_scene(turn_first = FALSE, text = FALSE)
  plain_label(first_anchor)
  left <- red_centre(snapshot_pixels("margin-stale"))
  close3d(stale$id)
  expect_gt(sqrt(sum((left - moved)^2)), 20)
})

test_that("fixed margin text keeps its edge when the view turns", {
  fixed <- margin_scene(turn_first = FALSE, floating = FALSE)
  anchor <- as.vector(rglvtk:::rglvtk_shape_vertices(fixed$label))
  kept <- red_centre(snapshot_pixels("margin-fixed"))
  close3d(fixed$id)
  plain <- margin_scene(turn_first = TRUE, text = FALSE)
  plain_label(anchor)
  same <- red_centre(snapshot_pixels("margin-fixed-plain"))
  close3d(plain$id)
  expect_lt(max(abs(kept - same)), 0.5)
})

test_that("margin text follows the data's box when more data comes", {
  id <- open3d(windowRect = c(0, 0, 160, 160), offscreen = TRUE)
  on.exit(close3d(id))
  points3d(c(0, 1), c(0, 1), c(0, 1), size = 4, color = "grey")
  bbox3d(color = c("white", "black"), xat = numeric(), yat = numeric(), zat = numeric())
  label <- mtext3d("MMMM", "x", line = 2, floating = FALSE, color = "red")
  first_anchor <- as.vector(rglvtk:::rglvtk_shape_vertices(label))
  # More data widens the box: the label (in the middle of the x edge) moves with it.
  points3d(c(-1, 3), c(0, 1), c(0, 1), size = 4, color = "grey")
  moved <- red_centre(snapshot_pixels("margin-grown"))
  pop3d(id = label)
  fresh <- mtext3d("MMMM", "x", line = 2, floating = FALSE, color = "red")
  expect_equal(as.vector(rglvtk:::rglvtk_shape_vertices(fresh))[1], 1)
  expect_lt(max(abs(red_centre(snapshot_pixels("margin-fresh")) - moved)), 0.5)
  pop3d(id = fresh)
  plain_label(first_anchor)
  stale <- red_centre(snapshot_pixels("margin-stale-box"))
  expect_gt(sqrt(sum((stale - moved)^2)), 3)
})

test_that("margin text without a bbox3d() decoration is an error, and adds nothing", {
  id <- open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d(id))
  points3d(0:1, 0:1, 0:1)
  n <- nrow(ids3d("all"))
  expect_error(text3d(NA, 1, 0, "a", margin = "x"), "bbox3d")
  expect_equal(nrow(ids3d("all")), n)
  # mtext3d() sets up rgl's invisible decoration first, as rgl does.
  expect_length(mtext3d("a", "x", floating = TRUE), 1)
  expect_equal(nrow(ids3d("bboxdeco")), 1)
})
