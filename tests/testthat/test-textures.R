# Texture arguments of rgl.material: textype, texmipmap, texminfilter,
# texmagfilter. Sprites show a texture exactly once across their square, so
# most pictures are of one sprite filling the middle of an orthographic view.

write_texture <- function(pixels) {
  file <- tempfile(fileext = ".png")
  png::writePNG(pixels, file)
  file
}

# One sprite of side 2 at the origin, spanning about 52 of 64 pixels.
textured_sprite <- function(texture, ...) {
  rgl.clear()
  rgl.viewpoint(fov = 0, zoom = 0.5)
  rgl.sprites(0, 0, 0, radius = 2, lit = FALSE, texture = texture, ...)
}

centre_colour <- function(img) round(img[32, 32, ])

test_that("the texture arguments have RGL's defaults and are checked by name", {
  m <- rgl.material()
  expect_identical(m[c("textype", "texmipmap", "texminfilter", "texmagfilter")],
                   list(textype = "rgb", texmipmap = FALSE, texminfilter = "linear",
                        texmagfilter = "linear"))
  expect_identical(rgl.material(textype = "luminance")$textype, "luminance")
  expect_identical(rgl.material(textype = "luminance.alpha")$textype, "luminance.alpha")
  expect_identical(rgl.material(textype = "a")$textype, "alpha")
  expect_identical(rgl.material(texminfilter = "linear.mipmap.n")$texminfilter,
                   "linear.mipmap.nearest")
  expect_error(rgl.material(textype = "rgbx"), "'textype' must be one of")
  expect_error(rgl.material(textype = c("rgb", "rgba")), "'textype'")
  expect_error(rgl.material(texmipmap = NA), "'texmipmap' must be TRUE or FALSE")
  expect_error(rgl.material(texminfilter = "linear.mipmap"), "'texminfilter' must be one of")
  expect_error(rgl.material(texminfilter = 1), "'texminfilter'")
  expect_error(rgl.material(texmagfilter = "linear.mipmap.linear"),
               "'texmagfilter' must be one of \"nearest\", \"linear\"")
  close_all()
  local_device()
  rgl.points(0, 0, 0)
  before <- rgl.scene()
  tex <- write_texture(matrix(0.5, 2, 2))
  expect_error(rgl.sprites(0, 0, 0, texture = tex, textype = "grey"), "'textype'")
  expect_error(rgl.surface(1:2, 1:2, matrix(0, 2, 2), texture = tex, texmagfilter = "cubic"),
               "'texmagfilter'")
  expect_error(rgl.spheres(0, 0, 0, texture = tex, texmipmap = "yes"), "'texmipmap'")
  expect_identical(rgl.scene(), before)
})

test_that("each textype takes colour and alpha from the image as OpenGL's formats do", {
  close_all()
  local_device()
  # One RGBA texel: orange, half transparent; over black, on a white material.
  rgba <- write_texture(array(rep(c(1, 0.5, 0, 0.5), each = 4), c(2, 2, 4)))
  colour <- function(type, color = "white") {
    textured_sprite(rgba, textype = type, color = color)
    centre_colour(snapshot_pixels(paste0("textype-", type)))
  }
  expect_equal(colour("rgb"), c(255, 128, 0), tolerance = 0.02)      # alpha ignored
  expect_equal(colour("rgba"), c(128, 64, 0), tolerance = 0.03)      # blended over black
  expect_equal(colour("alpha"), c(128, 128, 128), tolerance = 0.02)  # white at alpha 1/2
  expect_equal(colour("luminance"), c(255, 255, 255), tolerance = 0.02)  # red as grey
  expect_equal(colour("luminance.alpha"), c(128, 128, 128), tolerance = 0.02)
  # "alpha" keeps the material's colour; "rgb" multiplies it.
  expect_equal(colour("alpha", color = "red"), c(128, 0, 0), tolerance = 0.02)
  expect_equal(colour("rgb", color = "#808080"), c(128, 64, 0), tolerance = 0.03)
  # Only textypes that read alpha from an image with alpha are translucent.
  kinds <- c("rgb", "rgba", "alpha", "luminance", "luminance.alpha")
  translucent <- vapply(kinds, function(type) {
    textured_sprite(rgba, textype = type)
    rgl.scene()$shapes$translucent
  }, logical(1))
  expect_identical(unname(translucent), c(FALSE, TRUE, TRUE, FALSE, TRUE))

  # A grey image without alpha: "alpha" reads its grey as alpha (RGL's
  # particle textures), the other types as an opaque grey.
  grey <- write_texture(matrix(0.25, 2, 2))
  textured_sprite(grey, textype = "alpha", color = "yellow")
  expect_equal(centre_colour(snapshot_pixels("grey-alpha")), c(64, 64, 0), tolerance = 0.03)
  expect_true(rgl.scene()$shapes$translucent)
  for (type in c("rgb", "rgba", "luminance", "luminance.alpha")) {
    textured_sprite(grey, textype = type, color = "white")
    expect_equal(centre_colour(snapshot_pixels(paste0("grey-", type))), c(64, 64, 64),
                 tolerance = 0.03, label = type)
    expect_false(rgl.scene()$shapes$translucent, label = type)
  }
})

test_that("an alpha texture on a white material is a transparent and opaque pattern", {
  close_all()
  local_device()
  rgl.bg(color = "blue")
  # Grey 2 x 2 pattern: opaque where white, transparent where black.
  pattern <- write_texture(matrix(c(1, 0, 0, 1), 2, 2))
  textured_sprite(pattern, textype = "alpha", color = "white", texmagfilter = "nearest")
  img <- snapshot_pixels("alpha-pattern")
  quadrant <- function(r, c) round(img[r, c, ])
  # Image rows run top down; the texture's first row is at the sprite's top.
  expect_identical(quadrant(20, 20), c(255, 255, 255))
  expect_identical(quadrant(44, 44), c(255, 255, 255))
  expect_identical(quadrant(20, 44), c(0, 0, 255))
  expect_identical(quadrant(44, 20), c(0, 0, 255))
  # Outside the sprite: the background.
  expect_identical(quadrant(2, 2), c(0, 0, 255))
  expect_gt(sum(colour_mask(img, c(255, 255, 255), tol = 0)), 0.3 * 52^2)
  expect_gt(sum(colour_mask(img, c(0, 0, 255), tol = 0)), 0.5 * 64^2)
})

test_that("nearest magnification shows a 2 x 2 texture's texels as blocks; linear blends them", {
  close_all()
  local_device()
  tex <- write_texture(matrix(c(1, 0, 0, 1), 2, 2))
  inside <- function(img) img[10:54, 10:54, 1]
  textured_sprite(tex, color = "white", texmagfilter = "nearest")
  nearest <- inside(snapshot_pixels("mag-nearest"))
  textured_sprite(tex, color = "white", texmagfilter = "linear")
  linear <- inside(snapshot_pixels("mag-linear"))
  # Nearest: only the two texel values (and the black around the sprite).
  expect_setequal(unique(round(as.vector(nearest))), c(0, 255))
  # Linear: a ramp of greys between the texel centres.
  expect_gt(length(unique(round(as.vector(linear)))), 40)
  expect_gt(sum(linear > 40 & linear < 215), 0.3 * length(linear))
  expect_equal(linear[23, 23], 128, tolerance = 0.1)  # the sprite's centre: all four mixed
})

test_that("mipmaps turn a minified checkerboard grey; without them it aliases", {
  close_all()
  local_device()
  # 256 x 256 one-texel checks drawn about 52 pixels wide: 5 texels a pixel.
  checks <- write_texture((outer(1:256, 1:256, "+") %% 2) * 1)
  inside <- function(img) img[16:48, 16:48, 1]
  shot <- function(mipmap, filter) {
    textured_sprite(checks, color = "white", texmipmap = mipmap, texminfilter = filter)
    inside(snapshot_pixels(paste0("minified-", mipmap, "-", filter)))
  }
  nearest <- shot(FALSE, "nearest")
  linear <- shot(FALSE, "linear")
  mipmapped <- shot(TRUE, "linear.mipmap.linear")
  # Without mipmaps the samples hit single checks: black, white or their blends.
  expect_gt(sd(nearest), 100)
  expect_gt(sd(linear), 20)
  # The mipmap level at this size is the checks' average: an even grey.
  expect_lt(sd(mipmapped), 3)
  expect_equal(mean(mipmapped), 128, tolerance = 0.03)
  # Every mipmap filter averages here; RGL's rules for the others hold too:
  # a mipmap filter without texmipmap is "linear", texmipmap with "linear"
  # uses the full-size image only.
  expect_lt(sd(shot(TRUE, "nearest.mipmap.nearest")), 3)
  expect_identical(shot(FALSE, "linear.mipmap.linear"), linear)
  expect_identical(shot(TRUE, "linear"), linear)
})

test_that("textypes reach surfaces, spheres and the background sphere", {
  close_all()
  local_device()
  rgl.bg(color = "blue")
  rgba <- write_texture(array(rep(c(1, 0.5, 0, 0.5), each = 4), c(2, 2, 4)))
  rgl.viewpoint(phi = 90)
  rgl.surface(c(-1, 1), c(-1, 1), matrix(0, 2, 2), color = "white", lit = FALSE,
              texture = rgba, textype = "alpha")
  expect_true(rgl.scene()$shapes$translucent)
  expect_equal(centre_colour(snapshot_pixels("surface-alpha")), c(128, 128, 255),
               tolerance = 0.02)
  rgl.clear()
  rgl.spheres(0, 0, 0, color = "white", lit = FALSE, texture = rgba, textype = "rgb")
  expect_false(rgl.scene()$shapes$translucent)
  expect_equal(centre_colour(snapshot_pixels("sphere-rgb")), c(255, 128, 0), tolerance = 0.02)
  rgl.clear()
  rgl.spheres(0, 0, 0, color = "white", lit = FALSE, texture = rgba, textype = "luminance")
  expect_equal(centre_colour(snapshot_pixels("sphere-luminance")), c(255, 255, 255),
               tolerance = 0.02)
  rgl.clear()
  rgl.bg(sphere = TRUE, color = c("black", "white"), lit = FALSE, texture = rgba,
         textype = "luminance")
  expect_equal(centre_colour(snapshot_pixels("bg-luminance")), c(255, 255, 255),
               tolerance = 0.02)
  rgl.bg(sphere = TRUE, color = c("black", "white"), lit = FALSE, texture = rgba)
  expect_equal(centre_colour(snapshot_pixels("bg-rgb")), c(255, 128, 0), tolerance = 0.02)
})

test_that("two devices textured from one file both show it, whichever draws first", {
  # Textures are shared within a device only: a VTK texture drawn in one
  # window's GL context showed black in the other's.
  close_all()
  on.exit(close_all())
  red <- write_texture(array(rep(c(1, 0, 0), each = 16), c(4, 4, 3)))
  a <- rgl.open(64, 64, offscreen = TRUE)
  rgl.viewpoint(fov = 0, zoom = 0.5)
  rgl.sprites(0, 0, 0, radius = 2, lit = FALSE, texture = red)
  b <- rgl.open(64, 64, offscreen = TRUE)
  rgl.bg(color = "white", texture = red)
  for (dev in c(a, b, a)) {
    rgl.set(dev)
    img <- snapshot_pixels("shared-texture")
    expect_equal(as.numeric(img[32, 32, ]), c(255, 0, 0), tolerance = 2, info = dev)
  }
})
