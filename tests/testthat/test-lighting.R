# Lighting as RGL shipped it: a headlight on every new device, OpenGL's fixed-function
# lights per vertex with a local viewer (SPEC 5), compared with rgl 1.0.1's pixels; and
# the opt-in per-pixel lighting (rgl.quality(lighting = "pixel"), an infinite viewer),
# under which imposter spheres shade like meshes.

# Pixels of a sphere scene drawn with the given sphere quality.
sphere_scene <- function(spheres, fov, centres, radius, point = FALSE) {
  rgl.open(width = 256, height = 256, offscreen = TRUE,
           quality = list(spheres = spheres, segments = 64, antialias = "none",
                          lighting = "pixel"))
  on.exit(rgl.close())
  rgl.spheres(centres[, 1], centres[, 2], centres[, 3], radius = radius, color = "orange",
              specular = "grey40", shininess = 20)
  rgl.light(theta = 40, phi = 30, diffuse = "grey50", specular = "white")
  # A point light close to the spheres, fixed in the scene (light3d(x, y, z)).
  if (point) rgl.light(x = 1.2, y = 1.5, z = 1.6, viewpoint.rel = FALSE, diffuse = "grey60")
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

test_that("per-pixel lighting: a flat lit face has one colour, no radial hot spot", {
  local_device(200, 200)
  rgl.quality(lighting = "pixel")  # the model evaluated per pixel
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

test_that("per-pixel lighting: a lit face renders as the model's lighting computes it", {
  local_device(200, 200)
  rgl.quality(lighting = "pixel")  # the model evaluated per pixel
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
    lights = matrix(c(l, rgb("grey80"), rgb("yellow")), nrow = 1), at = c(0, 0, 0))
  expect_lte(max(abs(as.numeric(img[100, 100, ]) - 255 * lit[1:3])), 1.5)
})

# ---- point lights (light3d(x, y, z), rgl.light(x, y, z)) ---------------------------

rgb01 <- function(name) as.numeric(col2rgb(name)) / 255

# The pixel of `img` (a snapshot of the current device) where data point p is drawn.
pixel_at <- function(img, p, pr) {
  w <- rgl.user2window(p[1], p[2], p[3], projection = pr)
  img[nrow(img) - floor(w[2] * nrow(img)), floor(w[1] * ncol(img)) + 1, ]
}

# What the model's lighting (model::lightPoint) gives at data point p of a face with
# data normal (0, 0, 1), seen through rgl.projection() `pr` (rgl's model-view matrix
# takes data to eye coordinates), under one point light at eye position `light`.
model_at <- function(p, pr, light, base, specular, shininess, diffuse, light_specular) {
  eye <- (pr$model %*% c(p, 1))[1:3]
  n <- pr$model[1:3, 1:3] %*% c(0, 0, 1)
  n <- as.numeric(n / sqrt(sum(n^2)))
  stopifnot(n[3] > 0)  # the front is seen
  255 * rglvtk:::rglvtk_test_light_vertex(
    normal = n, towardsViewer = c(0, 0, 1), base = c(base, 1), ambient = c(0, 0, 0),
    specular = specular, shininess = shininess,
    lights = matrix(c(light, diffuse, light_specular, 1), nrow = 1), at = eye)[1:3]
}

# A 4 x 4 quad in the plane z = 0, one face (two triangles): any gradient is per pixel.
point_light_quad <- function() {
  rgl.quads(c(-2, 2, 2, -2), c(-2, -2, 2, 2), c(0, 0, 0, 0), color = "orange",
            specular = "grey40", shininess = 10)
}

# The data point of the quad (z = 0) drawn at the centre of the pixel nearest to p:
# where the ray through that pixel meets the plane.
pixel_centre_on_quad <- function(img, p, pr) {
  w <- rgl.user2window(p[1], p[2], p[3], projection = pr)
  col <- floor(w[1] * ncol(img)) + 1
  row <- nrow(img) - floor(w[2] * nrow(img))
  x <- (col - 0.5) / ncol(img)
  y <- (nrow(img) - row + 0.5) / nrow(img)
  ray <- rgl.window2user(c(x, x), c(y, y), c(0, 1), projection = pr)
  t <- ray[1, 3] / (ray[1, 3] - ray[2, 3])
  list(point = ray[1, ] + t * (ray[2, ] - ray[1, ]), pixel = img[row, col, ])
}

# The largest difference, over a grid of pixels of the quad, between the picture and
# the model for a light at eye position `light` (a function of the projection).
point_light_error <- function(img, light) {
  pr <- rgl.projection()
  grid <- as.matrix(expand.grid(x = seq(-1.5, 1.5, by = 0.5), y = seq(-1.5, 1.5, by = 0.5)))
  errors <- apply(grid, 1, function(q) {
    at <- pixel_centre_on_quad(img, c(q, 0), pr)
    want <- model_at(at$point, pr, light(pr), rgb01("orange"), rgb01("grey40"), 10,
                     rgb01("grey90"), rgb01("white"))
    max(abs(as.numeric(at$pixel) - want))
  })
  max(errors)
}

test_that("the model lights a point from a point light's direction, unattenuated", {
  light <- function(at, pos) {
    rglvtk:::rglvtk_test_light_vertex(
      normal = c(0, 0, 1), towardsViewer = c(0, 0, 1), base = c(1, 1, 1, 1),
      ambient = c(0, 0, 0), specular = c(0, 0, 0), shininess = 50,
      lights = matrix(c(pos, 1, 1, 1, 0, 0, 0, 1), nrow = 1), at = at)[1]
  }
  expect_equal(light(c(0, 0, 0), c(0, 0, 5)), 1)
  expect_equal(light(c(0, 0, 0), c(0, 0, 500)), 1)  # no attenuation
  expect_equal(light(c(3, 0, 0), c(0, 0, 3)), cos(pi / 4))
  expect_equal(light(c(0, 0, 0), c(0, 0, -1)), 0)  # behind the face
})

test_that("per-pixel lighting: a nearby point light draws a gradient as the model does", {
  local_device(200, 200)
  rgl.quality(lighting = "pixel")  # the model evaluated per pixel
  point_light_quad()
  rgl.clear("lights")
  rgl.light(x = 0.5, y = 0.3, z = 0.6, viewpoint.rel = FALSE, diffuse = "grey90")
  rgl.viewpoint(theta = 0, phi = 0, fov = 60)
  img <- snapshot_pixels("point-light-quad")
  pr <- rgl.projection()
  fixed <- function(pr) (pr$model %*% c(0.5, 0.3, 0.6, 1))[1:3]
  expect_lte(point_light_error(img, fixed), 1.5)
  # Under the lamp against a corner: a gradient of most of the range.
  under <- pixel_at(img, c(0.5, 0.3, 0), pr)
  far <- pixel_at(img, c(-1.5, -1.5, 0), pr)
  expect_gt(under[2] - far[2], 80)
  # The same face under a directional light has one colour.
  rgl.clear("lights")
  rgl.light(theta = 10, phi = 20, diffuse = "grey90")
  img <- snapshot_pixels("directional-quad")
  face <- img[50:150, 50:150, ]
  for (ch in 1:3) expect_lte(diff(range(face[, , ch])), 1)
})

test_that("viewpoint.rel: a point light moves with the viewer, or stays with the data", {
  start <- list(theta = 0, phi = 0, fov = 60)
  turned <- list(theta = 35, phi = 25, fov = 60)
  pictures <- list()
  for (rel in c(TRUE, FALSE)) {
    local_device(200, 200)
    rgl.quality(lighting = "pixel")
    point_light_quad()
    rgl.clear("lights")
    do.call(rgl.viewpoint, start)
    pr0 <- rgl.projection()
    # The same place in the first view: (0.5, 0.3, 0.6) in data coordinates.
    at0 <- (pr0$model %*% c(0.5, 0.3, 0.6, 1))[1:3]
    if (rel) {
      rgl.light(x = at0[1], y = at0[2], z = at0[3], diffuse = "grey90")
      light <- function(pr) at0
    } else {
      rgl.light(x = 0.5, y = 0.3, z = 0.6, viewpoint.rel = FALSE, diffuse = "grey90")
      light <- function(pr) (pr$model %*% c(0.5, 0.3, 0.6, 1))[1:3]
    }
    before <- snapshot_pixels(sprintf("point-rel-%s-before", rel))
    expect_lte(point_light_error(before, light), 1.5)
    do.call(rgl.viewpoint, turned)
    after <- snapshot_pixels(sprintf("point-rel-%s-after", rel))
    expect_lte(point_light_error(after, light), 1.5)
    pictures[[as.character(rel)]] <- list(before = before, after = after)
    rgl.close()
  }
  # Alike in the first view, apart once the view has turned.
  expect_lte(max(abs(pictures[["TRUE"]]$before - pictures[["FALSE"]]$before)), 2)
  expect_gt(max(abs(pictures[["TRUE"]]$after - pictures[["FALSE"]]$after)), 40)
})

test_that("per-pixel lighting: a point light at the eye lights the face most where nearest", {
  local_device(200, 200)
  rgl.quality(lighting = "pixel")  # the model evaluated per pixel
  point_light_quad()
  rgl.clear("lights")
  light3d(x = 0, y = 0, z = 0, diffuse = "grey90")
  rgl.viewpoint(theta = 0, phi = 0, fov = 60)
  img <- snapshot_pixels("point-at-eye")
  expect_lte(point_light_error(img, function(pr) c(0, 0, 0)), 1.5)
  # Straight ahead of the eye: the face's middle, brighter than its edge.
  expect_gt(img[100, 100, 2] - img[100, 20, 2], 5)
})

test_that("a point light among directional ones leaves their light as it was", {
  draw <- function(point) {
    local_device(128, 128)
    rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), c(0, 0, 0, 0), color = "orange")
    rgl.spheres(0.5, 0.5, 0.5, radius = 0.4, color = "skyblue")
    rgl.clear("lights")
    rgl.light(theta = 30, phi = 20, diffuse = "grey70", specular = "yellow")
    # VTK lights every shape of a renderer with a point light in its positional
    # shader code; a black one adds nothing.
    if (point) rgl.light(x = 0, y = 0, z = 1, diffuse = "black", specular = "black")
    rgl.light(theta = -40, phi = 10, viewpoint.rel = FALSE, diffuse = "grey40")
    rgl.viewpoint(theta = 20, phi = 30)
    img <- snapshot_pixels(sprintf("mixed-%s", point))
    rgl.close()
    img
  }
  expect_lte(max(abs(draw(TRUE) - draw(FALSE))), 1)
})

test_that("imposter spheres take point lights as meshes do", {
  centres <- rbind(c(-1.2, -1, 0), c(1, 1, 0.3))
  imposter <- sphere_scene("imposter", 60, centres, 0.8, point = TRUE)
  mesh <- sphere_scene("mesh", 60, centres, 0.8, point = TRUE)
  directional <- sphere_scene("imposter", 60, centres, 0.8)
  inside <- erode1(rowSums(imposter, dims = 2) > 0 & rowSums(mesh, dims = 2) > 0)
  expect_gt(sum(inside), 1000)
  for (ch in 1:3) {
    expect_lte(mean(abs(imposter[, , ch][inside] - mesh[, , ch][inside])), 2)
  }
  # The point light shows: brighter than the directional lights alone (in green: red
  # saturates).
  expect_gt(mean(imposter[, , 2][inside] - directional[, , 2][inside]), 8)
})

test_that("light3d() and rgl.light() check a point light's x, y, z before adding it", {
  local_device(64, 64)
  n <- nrow(rgl.scene()$lights)
  expect_error(light3d(x = 1), "'y' is missing")
  expect_error(light3d(x = 1, y = 2), "'z' is missing")
  expect_error(light3d(y = 1, z = 2), "'x' is missing")
  expect_error(rgl.light(x = 1, z = 2), "'y' is missing")
  expect_error(light3d(x = NA, y = 1, z = 1), "'x'")
  expect_error(light3d(x = 1, y = Inf, z = 1), "'y' must be a finite number")
  expect_error(light3d(x = "a", y = 1, z = 1), "'x' must be numeric")
  expect_error(light3d(x = 1:2, y = 1:2, z = 1:2), "one position")
  expect_error(light3d(x = list(x = 1, y = 2)), "'x' is a list")
  expect_error(light3d(x = 0, y = 0, z = 0, viewpoint.rel = NA), "'viewpoint.rel'")
  expect_error(light3d(x = 0, y = 0, z = 0, diffuse = "nocolour"), "'diffuse'")
  expect_equal(nrow(rgl.scene()$lights), n)
  # All three in x (a matrix, as ?light3d's example gives it), or three numbers.
  light3d(x = matrix(c(1, 2, 3), ncol = 3), viewpoint.rel = FALSE)
  rgl.light(x = 4, y = 5, z = 6)
  expect_warning(light3d(theta = 10, x = 0, y = 0, z = 1), "'theta' and 'phi' ignored")
  lights <- rgl.scene()$lights
  expect_equal(nrow(lights), n + 3)
  expect_equal(lights$finite, c(rep(FALSE, n), TRUE, TRUE, TRUE))
  expect_equal(lights$x, c(rep(NA, n), 1, 4, 0))
  expect_equal(lights$y, c(rep(NA, n), 2, 5, 0))
  expect_equal(lights$z, c(rep(NA, n), 3, 6, 1))
  expect_equal(lights$viewpoint.rel, c(rep(TRUE, n), FALSE, TRUE, TRUE))
  expect_equal(rgl.ids("lights")$id, lights$id)
  # At most 8 lights, point lights too; the 9th leaves the scene as it was.
  for (i in seq_len(8 - nrow(lights))) light3d(x = i, y = 0, z = 0)
  expect_error(light3d(x = 9, y = 0, z = 0))
  expect_equal(nrow(rgl.scene()$lights), 8)
})

test_that("?light3d's example runs: a point light moving through the scene with play3d()", {
  open3d(windowRect = c(0, 0, 128, 128), offscreen = TRUE)
  on.exit(close3d())
  # rgl 1.0.1's example as its help page has it, for half a second.
  z <- 2 * volcano
  x <- 10 * (1:nrow(z))
  y <- 10 * (1:ncol(z))
  zlim <- range(z)
  colorlut <- terrain.colors(zlim[2] - zlim[1] + 1)
  col <- colorlut[z - zlim[1] + 1]
  bg3d("gray50")
  surface3d(x, y, z, color = col, back = "lines")
  r <- max(y) - mean(y)
  lightid <- spheres3d(1, 1, 1, alpha = 0)
  frame <- function(time) {
    a <- pi * (time - 1)
    save <- par3d(skipRedraw = TRUE)
    clear3d(type = "lights")
    pop3d(id = lightid)
    xyz <- matrix(c(r * sin(a) + mean(x), r * cos(a) + mean(y), max(z)), ncol = 3)
    light3d(x = xyz, diffuse = "gray75", specular = "gray75", viewpoint.rel = FALSE)
    light3d(diffuse = "gray10", specular = "gray25")
    lightid <<- spheres3d(xyz, emission = "white", radius = 4)
    par3d(save)
    Sys.sleep(0.02)
    NULL
  }
  play3d(frame, duration = 0.5)
  lights <- rgl.scene()$lights
  expect_equal(lights$finite, c(TRUE, FALSE))
  expect_false(lights$viewpoint.rel[1])
  # On the circle of radius r about the middle of the data, at the top of the relief.
  expect_equal(sqrt((lights$x[1] - mean(x))^2 + (lights$y[1] - mean(y))^2), r)
  expect_equal(lights$z[1], max(z))
  expect_equal(nrow(ids3d()), 2)  # the surface and the lamp
})

# ---- the default lighting against rgl 1.0.1's pixels (SPEC 5) ------------------------

# A scene of helper-lighting-scenes.R drawn as tools/lighting-references.R drew it with
# rgl: on an open3d() device of 256 x 256.
lighting_scene_pixels <- function(name, lighting = "vertex") {
  open3d(windowRect = c(0, 0, 256, 256), offscreen = TRUE)
  on.exit(close3d())
  rgl.quality(lighting = lighting)
  eval(parse(text = lighting_scene_code(name)), envir = new.env())
  snapshot_pixels(paste0("lighting-", name, "-", lighting))
}

lighting_reference <- function(name) {
  as_picture(test_path("ref", "lighting", paste0(name, ".png")))
}

# The largest channel difference, 0..255, at each pixel.
pixel_difference <- function(a, b) apply(abs(as_picture(a) - as_picture(b)), c(1, 2), max)

test_that("a quad facing the headlight has rgl's colours at its centre and corners", {
  img <- lighting_scene_pixels("quad")
  ref <- lighting_reference("quad")
  # The quad covers pixels 51..206 in rgl's picture; its centre and its corners, two
  # pixels in.
  for (rc in list(c(128, 128), c(53, 53), c(53, 204), c(204, 53), c(204, 204))) {
    expect_lte(max(abs(as.numeric(img[rc[1], rc[2], 1:3]) - ref[rc[1], rc[2], ])), 3)
  }
  # Not white: the local viewer turns the half vector away at the corners, and Gouraud
  # interpolation spreads the corners' colour over the face (255, 231, 66 in rgl).
  expect_lt(img[128, 128, 3], 100)
  expect_lte(max(pixel_difference(img, ref)), 3)
})

test_that("a flat quad lit from the side takes one colour, rgl's", {
  img <- lighting_scene_pixels("quad-flat")
  ref <- lighting_reference("quad-flat")
  face <- img[60:196, 60:196, ]
  for (ch in 1:3) expect_lte(diff(range(face[, , ch])), 1)
  expect_lte(max(pixel_difference(img, ref)), 3)
})

test_that("a lit 20 x 20 surface matches rgl's pixels from three views", {
  for (name in c("surface-top", "surface-side", "surface-low")) {
    d <- pixel_difference(lighting_scene_pixels(name), lighting_reference(name))
    expect(max(d) <= 3, sprintf("%s differs from rgl's picture by up to %g / 255", name, max(d)))
  }
})

test_that("per-pixel lighting is an opt-in setting that changes the picture", {
  expect_equal(rgl.quality()$lighting, "vertex")
  expect_error(rgl.quality(lighting = "phong"), "lighting")
  vertex <- lighting_scene_pixels("quad")
  pixel <- lighting_scene_pixels("quad", "pixel")
  # With an infinite viewer the headlight's highlight covers the whole face: white.
  expect_equal(as.numeric(pixel[128, 128, ]), c(255, 255, 255))
  expect_gt(max(pixel_difference(vertex, pixel)), 100)
})
