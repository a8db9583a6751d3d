# rgl's normals, texcoords and indices of the primitive functions
# (R/primitive-attributes.R).

local_primitive_device <- function(env = parent.frame()) {
  local_device(96, 96, env = env)
  rgl.viewpoint(theta = 0, phi = 0, fov = 0)
}

test_that("indices use vertices again, as the vertices they name would", {
  local_primitive_device()
  xyz <- cbind(c(-1, 1, 1, -1), c(-1, -1, 1, 1), 0)
  idx <- c(1, 2, 3, 1, 3, 4)
  triangles3d(xyz, indices = idx, color = c("red", "green", "blue", "yellow"), lit = FALSE)
  shared <- snapshot_pixels("indices-shared")
  clear3d()
  triangles3d(xyz[idx, ], color = c("red", "green", "blue", "yellow")[idx], lit = FALSE)
  expanded <- snapshot_pixels("indices-expanded")
  expect_lt(max(abs(shared - expanded)), 3)
  expect_gt(count_not(shared, c(255, 255, 255)), 0.5 * 96 * 96)
  clear3d()
  id <- quads3d(xyz, indices = 4:1, color = "purple")
  expect_equal(rgl.attrib.count(id, "vertices"), 4L)
  id <- segments3d(xyz, indices = c(1, 3, 2, 4), color = c("red", "blue", "green", "black"))
  expect_equal(unname(rgl.attrib(id, "vertices")), unname(xyz[c(1, 3, 2, 4), ]))
  expect_equal(unname(rgl.attrib(id, "colors")[, 1:3]),
               unname(t(col2rgb(c("red", "green", "blue", "black"))) / 255))
  id <- lines3d(xyz, indices = c(1, 2, 3, 4, 1))
  expect_equal(rgl.attrib.count(id, "vertices"), 8L)  # 4 segments
})

test_that("normals shade faces and texcoords place the texture", {
  local_primitive_device()
  xyz <- cbind(c(-1, 1, 1, -1), c(-1, -1, 1, 1), 0)
  quads3d(xyz, color = "white", normals = matrix(c(0, 0, 1), 4, 3, byrow = TRUE))
  facing <- snapshot_pixels("normals-facing")
  clear3d()
  id <- quads3d(xyz, color = "white", normals = cbind(1, 0, c(0.3, 0.3, 0.3, 0.3)))
  turned <- snapshot_pixels("normals-turned")
  centre <- function(img) mean(img[40:56, 40:56, 1:3])
  # The headlight on a face whose normals turn away from it: darker.
  expect_lt(centre(turned), centre(facing) - 40)
  expect_equal(unname(rgl.attrib(id, "normals")[1, ]), c(1, 0, 0.3) / sqrt(1.09), tolerance = 1e-6)

  clear3d()
  tex <- tempfile(fileext = ".png")
  img <- array(0, c(16, 16, 3))
  img[, 1:8, 1] <- 1  # left half red, right half blue
  img[, 9:16, 3] <- 1
  png::writePNG(img, tex)
  st <- cbind(c(0, 1, 1, 0), c(0, 0, 1, 1))
  quads3d(xyz, color = "white", lit = FALSE, texture = tex, texcoords = st)
  plain <- snapshot_pixels("texcoords-plain")
  clear3d()
  quads3d(xyz, color = "white", lit = FALSE, texture = tex, texcoords = st[c(2, 1, 4, 3), ])
  mirrored <- snapshot_pixels("texcoords-mirrored")
  # A quarter and three quarters across the quad, on the middle row.
  covered <- which(!colour_mask(plain, c(255, 255, 255))[48, ])
  at <- round(stats::quantile(covered, c(0.25, 0.75)))
  expect_gt(length(covered), 30)
  expect_true(all(plain[48, at[1], ] > c(200, -1, -1)) && plain[48, at[1], 3] < 60)
  expect_true(plain[48, at[2], 3] > 200 && plain[48, at[2], 1] < 60)
  expect_true(mirrored[48, at[1], 3] > 200 && mirrored[48, at[1], 1] < 60)
  expect_true(mirrored[48, at[2], 1] > 200 && mirrored[48, at[2], 3] < 60)
})

test_that("bad normals, texcoords and indices are errors naming them, and draw nothing", {
  local_primitive_device()
  xyz <- cbind(c(-1, 1, 0), c(-1, -1, 1), 0)
  before <- nrow(ids3d())
  expect_error(triangles3d(xyz, indices = c(1, 2, 4)), "'indices'")
  expect_error(triangles3d(xyz, indices = c(1, 2, NA)), "'indices'")
  expect_error(triangles3d(xyz, indices = 1:2), "'indices'")
  expect_error(triangles3d(xyz, normals = matrix(1, 2, 3)), "'normals'")
  expect_error(triangles3d(xyz, normals = matrix(c(0, 0, NaN), 3, 3)), "'normals'")
  expect_error(triangles3d(xyz, texcoords = "a"), "'texcoords'")
  expect_error(points3d(xyz, normals = xyz), "'normals'")
  expect_error(lines3d(xyz, texcoords = xyz[, 1:2]), "'texcoords'")
  expect_error(rgl.triangles(xyz[, 1], xyz[, 2], xyz[, 3], indices = 0:2), "'indices'")
  expect_equal(nrow(ids3d()), before)
  # The classic functions take them too, with their own material defaults.
  id <- rgl.triangles(xyz[, 1], xyz[, 2], xyz[, 3], normals = matrix(c(0, 0, 1), 3, 3, byrow = TRUE))
  expect_equal(unname(rgl.attrib(id, "normals")), matrix(c(0, 0, 1), 3, 3, byrow = TRUE))
})
