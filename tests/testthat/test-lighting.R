# Lighting as RGL shipped it: a headlight on every new device, OpenGL's
# infinite-viewer specular term, imposter spheres shaded like meshes.

# Pixels of a sphere scene drawn with the given sphere quality.
sphere_scene <- function(spheres, fov, centres, radius) {
  rgl.open(width = 256, height = 256, offscreen = TRUE,
           quality = list(spheres = spheres, segments = 64, antialias = "none"))
  on.exit(rgl.close())
  rgl.spheres(centres[, 1], centres[, 2], centres[, 3], radius = radius, color = "orange",
              specular = "grey40", shininess = 20)
  rgl.light(theta = 40, phi = 30, diffuse = "grey50", specular = "white")
  rgl.viewpoint(theta = 0, phi = 0, fov = fov)
  snapshot_pixels(sprintf("spheres-%s-fov%d", spheres, fov))
}

# Grows a logical mask by one pixel (8-neighbourhood).
dilate1 <- function(m) {
  out <- m
  n <- nrow(m)
  k <- ncol(m)
  for (dy in -1:1) for (dx in -1:1) {
    shifted <- matrix(FALSE, n, k)
    rows <- max(1, 1 + dy):min(n, n + dy)
    cols <- max(1, 1 + dx):min(k, k + dx)
    shifted[rows, cols] <- m[rows - dy, cols - dx]
    out <- out | shifted
  }
  out
}

erode1 <- function(m) !dilate1(!m)

test_that("imposter spheres shade and outline like 64-segment meshes", {
  layouts <- list(
    centred = list(centres = matrix(0, 1, 3), radius = 1),
    corners = list(centres = rbind(c(-2, -2, 0), c(2, 2, 0), c(2, -2, 0)), radius = 0.7))
  for (fov in c(60, 120)) {
    for (name in names(layouts)) {
      l <- layouts[[name]]
      imposter <- sphere_scene("imposter", fov, l$centres, l$radius)
      mesh <- sphere_scene("mesh", fov, l$centres, l$radius)
      a <- rowSums(imposter, dims = 2) > 0
      b <- rowSums(mesh, dims = 2) > 0
      where <- sprintf("%s, fov %d (%s, %s)", name, fov, attr(imposter, "file"),
                       attr(mesh, "file"))
      expect_gt(sum(a), 200)
      # The silhouettes agree within one pixel.
      expect(all(a <= dilate1(b)) && all(b <= dilate1(a)),
             sprintf("silhouettes differ by more than 1 px: %s", where))
      inside <- erode1(a & b)
      for (ch in 1:3) {
        d <- mean(abs(imposter[, , ch][inside] - mesh[, , ch][inside]))
        expect(d <= 2, sprintf("channel %d differs by %.2f on average: %s", ch, d, where))
      }
    }
  }
})

test_that("a centred imposter sphere is as high as it is wide (no clipped silhouette)", {
  img <- sphere_scene("imposter", 60, matrix(0, 1, 3), 1)
  m <- rowSums(img, dims = 2) > 0
  width <- max(rowSums(m))
  height <- max(colSums(m))
  expect_lte(abs(width - height), 1)
})

test_that("a new device has a headlight, so faces turned up are lit", {
  local_device(128, 128)
  lights <- rgl.scene()$lights
  expect_equal(nrow(lights), 1)
  expect_true(lights$viewpoint.rel)
  # The top of a box seen from above at an angle: a fixed light at
  # theta = phi = 0 would leave it black.
  rgl.quads(c(-1, 1, 1, -1), c(0, 0, 0, 0), c(1, 1, -1, -1), color = "red")
  rgl.viewpoint(theta = 30, phi = 40)
  img <- snapshot_pixels("headlight-top")
  expect_gt(max(img[, , 1]), 150)
  expect_gt(share_of_colour(img, c(0, 0, 0), tol = 2), 0.1)  # the background
})

test_that("rgl.light() is viewpoint-relative by default", {
  local_device(64, 64)
  rgl.light()
  expect_true(all(rgl.scene()$lights$viewpoint.rel))
  rgl.light(viewpoint.rel = FALSE)
  expect_equal(rgl.scene()$lights$viewpoint.rel, c(TRUE, TRUE, FALSE))
})

test_that("a flat lit face has one colour: no radial hot spot", {
  local_device(200, 200)
  rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), c(0, 0, 0, 0), color = "orange")
  rgl.clear("lights")
  rgl.light(theta = 20, phi = 10)
  rgl.viewpoint(theta = 0, phi = 0, fov = 60)
  img <- snapshot_pixels("flat-specular")
  face <- img[60:140, 60:140, ]
  for (ch in 1:3) expect_lte(diff(range(face[, , ch])), 1)
  # Blinn's half vector with an infinite viewer: (n . h)^50 for a light 20
  # and 10 degrees off the view direction, added to the diffuse term.
  l <- c(sin(20 * pi / 180) * cos(10 * pi / 180), sin(10 * pi / 180),
         cos(20 * pi / 180) * cos(10 * pi / 180))
  h <- (l + c(0, 0, 1)) / sqrt(sum((l + c(0, 0, 1))^2))
  spec <- h[3]^50
  diffuse <- l[3]
  expected <- pmin(255, round(255 * (c(1, 165 / 255, 0) * diffuse + spec)))
  expect_lte(max(abs(as.numeric(face[40, 40, ]) - expected)), 1.5)
})

test_that("a light's specular colour colours the highlight", {
  local_device(128, 128)
  rgl.clear("lights")
  rgl.light(specular = "black")
  rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), c(0, 0, 0, 0), color = "orange")
  rgl.viewpoint(theta = 0, phi = 0)
  img <- snapshot_pixels("black-specular")
  # Facing the headlight: diffuse only, the material's colour.
  expect_lte(max(abs(as.numeric(img[64, 64, ]) - c(255, 165, 0))), 1.5)
})

test_that("the bbox takes its material: emission shows without lights", {
  local_device(128, 128)
  rgl.clear("lights")
  rgl.points(c(-1, 1), c(-1, 1), c(-1, 1))
  rgl.bbox(color = c("#000000", "white"), emission = "#333377", xlen = 0, ylen = 0, zlen = 0)
  rgl.viewpoint(theta = 30, phi = 20)
  img <- snapshot_pixels("bbox-emission")
  expect_gt(share_of_colour(img, c(0x33, 0x33, 0x77), tol = 2), 0.2)
})

test_that("a translucent bbox is blended over what lies behind it", {
  local_device(128, 128)
  rgl.bg(color = "white")
  rgl.points(c(-1, 1), c(-1, 1), c(-1, 1), color = "black")
  rgl.bbox(color = c("blue", "black"), alpha = 0.5, lit = FALSE, xlen = 0, ylen = 0, zlen = 0)
  rgl.viewpoint(theta = 30, phi = 20)
  img <- snapshot_pixels("bbox-alpha")
  # Half blue over white.
  expect_gt(share_of_colour(img, c(128, 128, 255), tol = 3), 0.2)
  expect_true(rgl.scene()$pipeline$translucent)
})

test_that("the default material colour is white, as in every RGL release", {
  expect_equal(as.numeric(rgl.material()$color), c(1, 1, 1))
  local_device(64, 64)
  rgl.points(0, 0, 0, size = 9, lit = FALSE)
  img <- snapshot_pixels("default-colour")
  expect_equal(as.numeric(img[32, 32, ]), c(255, 255, 255))
})

test_that("labels are not lit: white text stays white whatever the lights", {
  local_device(200, 80)
  rgl.clear("lights")
  rgl.light(theta = 20, phi = 60)  # away from the viewer
  rgl.points(c(-1, 1), c(0, 0), c(0, 0), color = "black", lit = FALSE)
  rgl.texts(0, 0, 0, "MMMM", color = "white")
  rgl.bbox(color = c("black", "white"), lit = FALSE, xlen = 2, ylen = 0, zlen = 0)
  img <- snapshot_pixels("unlit-text")
  expect_equal(max(img[, , 2]), 255)
  expect_gt(sum(img[, , 1] == 255 & img[, , 2] == 255 & img[, , 3] == 255), 40)
})

test_that("a lit face renders as the model's lighting computes it", {
  local_device(200, 200)
  rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), c(0, 0, 0, 0), color = "orange",
            ambient = "grey20", specular = "grey60", shininess = 20)
  rgl.clear("lights")
  rgl.light(theta = 30, phi = 20, ambient = "white", diffuse = "grey80", specular = "yellow")
  rgl.viewpoint(theta = 0, phi = 0, fov = 60)
  img <- snapshot_pixels("model-lighting")
  # The headlight-relative light in eye coordinates, as rgl.light() places it.
  th <- 30 * pi / 180
  ph <- 20 * pi / 180
  l <- c(sin(th) * cos(ph), sin(ph), cos(th) * cos(ph))
  rgb <- function(name) as.numeric(col2rgb(name)) / 255
  lit <- rglvtk:::rglvtk_test_light_vertex(
    normal = c(0, 0, 1), towardsViewer = c(0, 0, 1), base = c(rgb("orange"), 1),
    ambient = rgb("grey20") * 1, specular = rgb("grey60"), shininess = 20,
    lights = matrix(c(l, rgb("grey80"), rgb("yellow")), nrow = 1))
  expect_lte(max(abs(as.numeric(img[100, 100, ]) - 255 * lit[1:3])), 1.5)
})
