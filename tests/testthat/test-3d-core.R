# The rgl 1.x *3d layer: devices, r3dDefaults, material3d() persistence, par3d() round
# trips, view3d(), clear3d(), and errors that name the argument and leave the scene alone.

local_device3d <- function(width = 64, height = 64, env = parent.frame()) {
  id <- open3d(windowRect = c(0, 0, width, height), offscreen = TRUE)
  withr::defer(if (id %in% rglvtk:::rglvtk_device_ids()) close3d(id), envir = env)
  id
}

test_that("open3d() applies r3dDefaults", {
  local_device3d()
  s <- rgl.scene()
  expect_equal(s$background$color, c(1, 1, 1))
  expect_equal(s$viewpoint$fov, 30)
  expect_equal(c(s$viewpoint$theta, s$viewpoint$phi), c(0, 0))
  expect_equal(par3d("userMatrix"), r3dDefaults$userMatrix)
  expect_equal(material3d("color"), "#000000")
  expect_equal(material3d("size"), 3)
  expect_equal(material3d("lwd"), 1)
  expect_equal(par3d("zoom"), 1)
  expect_equal(par3d("FOV"), 30)
  expect_equal(par3d("windowRect"), c(0L, 0L, 64L, 64L))
  expect_equal(unname(par3d("viewport")), c(0L, 0L, 64L, 64L))
  expect_equal(unname(par3d("mouseMode")), r3dDefaults$mouseMode)
  expect_equal(nrow(rgl.scene()$lights), 1L)
})

test_that("open3d() takes entries of params by name and checks them first", {
  n <- length(rglvtk:::rglvtk_device_ids())
  expect_error(open3d(FOV = "wide", offscreen = TRUE), "'FOV'")
  expect_error(open3d(nonsense = 1, offscreen = TRUE), "'nonsense'")
  expect_equal(length(rglvtk:::rglvtk_device_ids()), n)
  id <- open3d(FOV = 0, bg = list(color = "black"), material = list(color = "red"),
               windowRect = c(10, 10, 74, 42), offscreen = TRUE)
  on.exit(close3d(id))
  expect_equal(par3d("FOV"), 0)
  expect_equal(rgl.scene()$background$color, c(0, 0, 0))
  expect_equal(material3d("color"), "#FF0000")
  expect_equal(rgl.scene()$device[c("width", "height")], list(width = 64L, height = 32L))
  expect_equal(par3d("windowRect"), c(10L, 10L, 74L, 42L))
})

test_that("cur3d(), set3d() and close3d() manage the devices", {
  a <- local_device3d()
  b <- local_device3d()
  expect_equal(cur3d(), b)
  expect_equal(set3d(a), b)
  expect_equal(cur3d(), a)
  expect_error(set3d(99999), "'which'")
  expect_error(close3d(99999), "'dev'")
  close3d(c(a, b))
  expect_false(any(c(a, b) %in% rglvtk:::rglvtk_device_ids()))
})

test_that("material3d() persists per device; a call's own arguments do not", {
  local_device3d()
  old <- material3d(color = "red", alpha = 0.5)
  expect_equal(old, list(color = "#000000", alpha = 1))
  expect_equal(material3d("color"), "#FF0000")
  expect_equal(material3d("color", "alpha"), list(color = "#FF0000", alpha = 0.5))
  id <- points3d(1:3, 1:3, 1:3, color = "blue")
  expect_equal(material3d("color"), "#FF0000")
  expect_true(rgl.scene()$shapes$translucent[rgl.scene()$shapes$id == id])
  material3d(old)
  expect_equal(material3d()[c("color", "alpha")], list(color = "#000000", alpha = 1))
  expect_error(material3d(color = "nocolour"), "'color'")
  expect_error(material3d(shininess = 500), "'shininess'")
  expect_error(material3d(sparkle = TRUE), "'sparkle'")
  expect_equal(material3d("color"), "#000000")
  expect_error(points3d(1, 1, 1, sparkle = TRUE), "'sparkle'")
  expect_equal(nrow(ids3d()), 1L)
  # col is rgl's alias, and partial names work.
  material3d(col = "green", shin = 10)
  expect_equal(material3d("color"), "#00FF00")
  expect_equal(material3d("shininess"), 10)
})

test_that("the *3d primitives add one shape each and return its id", {
  local_device3d()
  ids <- c(points3d(1:4, 1:4, 0), lines3d(1:4, c(1, 2, 1, 2), 0),
           segments3d(1:4, 1:4, 0), triangles3d(c(0, 1, 0), c(0, 0, 1), 0),
           quads3d(c(0, 1, 1, 0), c(0, 0, 1, 1), 1), spheres3d(0, 0, 0, radius = 0.5),
           sprites3d(1, 1, 1), text3d(0, 0, 2, "label"), texts3d(0, 0, 3, text = "t"),
           surface3d(1:3, 1:4, matrix(1:12, 3, 4)), abclines3d(0, 0, 0, 1, 0, 0),
           planes3d(0, 0, 1, 0), clipplanes3d(0, 0, 1, 5))
  s <- rgl.scene()$shapes
  expect_equal(s$id, ids)
  expect_equal(s$kind, c("points", "lines", "lines", "triangles", "quads", "spheres",
                         "sprites", "texts", "texts", "surface", "abclines", "planes",
                         "clipplanes"))
  # lines3d is a strip: 3 segments through 4 vertices.
  expect_equal(s$primitives[2], 3)
  expect_equal(s$primitives[3], 2)
  expect_error(segments3d(1:3, 1:3, 1:3), "segments3d needs a multiple of 2")
  expect_error(spheres3d(0, 0, 0, radius = -1), "'radius'")
  expect_equal(nrow(rgl.scene()$shapes), length(ids))
})

test_that("surface3d() takes z as heights: the surface stands up in z", {
  local_device3d()
  surface3d(c(0, 10), c(0, 20), matrix(c(0, 0, 0, 3), 2, 2))
  expect_equal(rgl.scene()$bounds, c(0, 10, 0, 20, 0, 3))
  expect_error(surface3d(1:3, 1:4, matrix(1:6, 3, 2)), "'z'")
  expect_error(surface3d(matrix(1:6, 3), 1:2, matrix(1:4, 2)), "'x'")
  expect_error(surface3d(1:2, 1:2, matrix(1:4, 2), normal_x = 1:4), "'normal_y'")
  expect_error(surface3d(1:2, 1:2, matrix(1:4, 2), texture_s = 1:4, texture_t = 1:3),
               "'texture_t'")
  expect_equal(nrow(rgl.scene()$shapes), 1)
})

test_that("surface3d() draws rgl's parametric surfaces with given normals and a texture", {
  # rgl's globe (its persp3d example): matrices of nodes, outward normals, a
  # map as texture; the side facing the viewer is lit and textured.
  local_device3d(96, 96)
  lat <- matrix(seq(90, -90, length.out = 30) * pi / 180, 30, 30, byrow = TRUE)
  long <- matrix(seq(-180, 180, length.out = 30) * pi / 180, 30, 30)
  x <- cos(lat) * cos(long)
  y <- cos(lat) * sin(long)
  z <- sin(lat)
  map <- tempfile(fileext = ".png")
  png::writePNG(array(rep(c(0.1, 0.8, 0.2), each = 64), c(8, 8, 3)), map)
  surface3d(x, y, z, color = "white", specular = "black", texture = map,
            normal_x = x, normal_y = y, normal_z = z)
  expect_equal(rgl.scene()$bounds, c(-1, 1, -1, 1, -1, 1), tolerance = 0.01)
  centre <- snapshot_pixels("globe")[48, 48, ]
  expect_gt(centre[2], 150)                    # green: textured, lit from the front
  expect_lt(centre[1], 60)
  # The same nodes with inward normals: the front is dark (one-sided lighting of
  # the given normals, as rgl draws them).
  clear3d()
  surface3d(x, y, z, color = "white", specular = "black", normal_x = -x, normal_y = -y,
            normal_z = -z)
  expect_lt(max(snapshot_pixels("globe-inward")[48, 48, ]), 60)
})

test_that("par3d() reads everything and round-trips what it sets", {
  local_device3d()
  spheres3d(0, 0, 0, radius = 1)
  all <- par3d()
  expect_setequal(names(all), rglvtk:::par3d_names)
  settable <- par3d(no.readonly = TRUE)
  expect_false("modelMatrix" %in% names(settable))
  m <- orbit <- rglvtk:::orbit_matrix(30, 20)
  old <- par3d(userMatrix = m, scale = c(1, 2, 3), zoom = 0.5, FOV = 45, cex = 2,
               family = "serif", font = 2L, mouseMode = c(left = "zoom"), skipRedraw = TRUE)
  expect_equal(old$FOV, 30)
  expect_equal(par3d("userMatrix"), m)
  expect_equal(par3d("scale"), c(1, 2, 3))
  expect_equal(par3d("zoom"), 0.5)
  expect_equal(par3d("FOV"), 45)
  expect_equal(par3d("cex"), 2)
  expect_equal(par3d("mouseMode")[["left"]], "zoom")
  expect_true(par3d("skipRedraw"))
  expect_match(par3d("fontname"), "Serif-Bold")
  expect_equal(rgl.scene()$viewpoint$zoom, 0.5)
  par3d(old)
  expect_equal(par3d("FOV"), 30)
  expect_equal(par3d("zoom"), 1)
  expect_equal(par3d("scale"), c(1, 1, 1))
  expect_equal(par3d("userMatrix"), r3dDefaults$userMatrix)
  # modelMatrix and projMatrix are rgl.projection()'s.
  expect_equal(par3d("modelMatrix"), rgl.projection()$model)
  expect_equal(par3d("projMatrix"), rgl.projection()$proj)
  expect_equal(par3d("bbox"), c(-1, 1, -1, 1, -1, 1))
  expect_equal(par3d("activeSubscene"), currentSubscene3d())
})

test_that("par3d() errors name the parameter and change nothing", {
  local_device3d()
  before <- rgl.scene()$viewpoint
  expect_error(par3d(FOV = 45, zoom = -1), "'zoom'")
  expect_error(par3d(userMatrix = diag(3)), "'userMatrix'")
  expect_error(par3d(scale = c(1, 0, 1)), "'scale'")
  # As rgl: a read-only parameter is a warning, not an error (test-par3d.R).
  expect_warning(par3d(bbox = 1:6), 'parameter "bbox" cannot be set')
  expect_error(par3d(sparkle = 1), "'sparkle'")
  expect_error(par3d(mouseMode = "wiggle"), "'mouseMode'")
  expect_equal(rgl.scene()$viewpoint, before)
  expect_error(par3d(windowRect = c(0, 0, 100, -100)), "'windowRect'")
})

test_that("view3d(theta, phi) is rgl's user matrix and gives rgl.viewpoint()'s camera", {
  local_device3d()
  triangles3d(c(0, 1, 0), c(0, 0, 1), c(0, 0, 0))
  view3d(theta = 40, phi = 25, fov = 50)
  expect_equal(par3d("userMatrix"), rglvtk:::orbit_matrix(40, 25))
  expect_equal(par3d("FOV"), 50)
  expect_equal(par3d("zoom"), 1)
  p3d <- rgl.projection()
  rgl.viewpoint(theta = 40, phi = 25, fov = 50)
  expect_equal(par3d("userMatrix"), rglvtk:::orbit_matrix(40, 25))
  expect_equal(rgl.projection()$proj, p3d$proj)
  expect_equal(rgl.projection()$model %*% c(0.3, 0.2, 0.1, 1),
               p3d$model %*% c(0.3, 0.2, 0.1, 1))
  view3d(userMatrix = diag(4), zoom = 0.25)
  expect_equal(par3d("userMatrix"), diag(4))
  expect_equal(par3d("zoom"), 0.25)
  expect_warning(view3d(phi = 120), "'phi'")
  expect_error(view3d(zoom = 0), "'zoom'")
})

test_that("clear3d() clears shapes, puts the material back, and the viewpoint on request", {
  local_device3d()
  points3d(1, 1, 1)
  material3d(color = "red")
  par3d(FOV = 10, userMatrix = diag(4))
  clear3d()
  expect_equal(nrow(ids3d()), 0L)
  expect_equal(material3d("color"), "#000000")
  expect_equal(par3d("FOV"), 10)
  clear3d("viewpoint")
  expect_equal(par3d("FOV"), 30)
  expect_equal(par3d("userMatrix"), r3dDefaults$userMatrix)
  clear3d("lights")
  expect_equal(nrow(rgl.scene()$lights), 0L)
  light3d()
  expect_equal(rgl.scene()$lights$phi, 15)
  bg3d("black")
  clear3d("background")
  expect_equal(rgl.scene()$background$color, c(1, 1, 1))
  expect_error(clear3d("everything"), "'type'")
})

test_that("getr3dDefaults() merges a global r3dDefaults", {
  expect_equal(getr3dDefaults("FOV"), 30)
  assign("r3dDefaults", list(FOV = 10, material = list(lit = FALSE)), envir = globalenv())
  on.exit(rm("r3dDefaults", envir = globalenv()))
  expect_equal(getr3dDefaults("FOV"), 10)
  expect_equal(getr3dDefaults("material"), list(color = "black", fog = TRUE, lit = FALSE))
})

test_that("snapshot3d() writes a PNG; webshot is a note, a new size is the snapshot's", {
  local_device3d()
  spheres3d(0, 0, 0)
  f <- tempfile(fileext = ".png")
  expect_equal(snapshot3d(f), f)
  expect_equal(dim(png::readPNG(f))[1:2], c(64L, 64L))
  expect_message(snapshot3d(f, webshot = TRUE), "WebGL")
  expect_equal(dim(png::readPNG(snapshot3d(f, width = 100)))[1:2], c(64L, 100L))
  expect_equal(par3d("windowRect"), c(0L, 0L, 64L, 64L))
})

test_that("the *3d functions open a device the rgl 1.x way when none is open", {
  close_all()
  id <- points3d(0, 0, 0)
  on.exit(close_all())
  expect_equal(rgl.scene()$background$color, c(1, 1, 1))
  expect_equal(material3d("color"), "#000000")
})

test_that("the rgl.* and *3d layers share one scene", {
  local_device3d()
  a <- rgl.points(0, 0, 0)
  b <- points3d(1, 1, 1)
  expect_equal(ids3d()$id, c(a, b))
  rgl.viewpoint(theta = 10, phi = 5)
  expect_equal(par3d("userMatrix"), rglvtk:::orbit_matrix(10, 5))
  rgl.clear()
  expect_equal(nrow(ids3d()), 0L)
})

test_that("material3d(id = ) reads an object's material, as rgl does", {
  local_device3d()
  material3d(shininess = 20)
  pts <- points3d(1:10, 1:10, 1:10, col = c("red", "blue"), alpha = c(0.5, 1), size = 6)
  m <- material3d(id = pts)
  expect_named(m, names(material3d()))
  # Colours per vertex, recycled as drawn; alpha in the 1/255 steps it is drawn with.
  expect_equal(m$color, rep(c("#FF0000", "#0000FF"), 5))
  expect_equal(m$alpha, rep(c(128 / 255, 1), 5))
  expect_true(m$isTransparent)
  expect_equal(m$size, 6)
  expect_equal(m$shininess, 20)
  # One colour when all vertices have it; a face drawn as lines reports its lwd.
  quad <- quads3d(c(0, 1, 1, 0), c(0, 0, 1, 1), 0, col = "orange", front = "lines",
                  back = "culled", lwd = 4, tag = "q")
  expect_equal(material3d(c("color", "front", "back", "lwd", "tag"), id = quad),
               list(color = "#FFA500", front = "lines", back = "culled", lwd = 4, tag = "q"))
  expect_false(material3d("isTransparent", id = quad))
  # Items: spheres and labels have a colour each.
  sph <- spheres3d(1:3, 0, 0, radius = 0.1, col = c("green", "white", "black"))
  expect_equal(material3d("color", id = sph), c("#00FF00", "#FFFFFF", "#000000"))
  lab <- text3d(1:2, 0, 0, c("a", "b"), col = c("red", "blue"))
  expect_equal(material3d("color", id = lab), c("#FF0000", "#0000FF"))
  tex <- tempfile(fileext = ".png")
  png::writePNG(array(1, c(2, 2, 3)), tex)
  srf <- surface3d(1:3, 1:3, matrix(1:9, 3), col = "grey", texture = tex,
                   polygon_offset = c(1, 2), depth_test = "lequal")
  expect_equal(material3d(c("texture", "polygon_offset", "depth_test"), id = srf),
               list(texture = tex, polygon_offset = c(1, 2), depth_test = "lequal"))
  expect_null(material3d("texture", id = pts))
  box <- bbox3d(color = c("navy", "red"))
  expect_equal(material3d("color", id = box), c("#000080", "#FF0000"))
  # Errors name 'id' and change nothing.
  before <- material3d()
  expect_error(material3d(id = 999), "'id'.*999")
  expect_error(material3d(id = "a"), "'id'")
  expect_error(material3d(color = "red", id = pts), "'id'.*cannot be set")
  expect_equal(material3d(), before)
  expect_equal(material3d("color", id = pts), rep(c("#FF0000", "#0000FF"), 5))
})

test_that("faces drawn as lines are lwd wide and as points size wide, as in rgl", {
  local_device3d(128, 128)
  view3d(0, 0, fov = 0)
  dark <- function(...) {
    clear3d()
    quads3d(c(-1, 1, 1, -1), c(-1, -1, 1, 1), 0, lit = FALSE, ...)
    sum(snapshot_pixels("face-width")[, , 1] < 128)
  }
  # size = 3 and lwd = 1 are rgl 1.x's defaults: the outline is one pixel wide.
  thin <- dark(front = "lines", back = "lines")
  expect_gt(thin, 150)
  wide <- dark(front = "lines", back = "lines", lwd = 3)
  expect_gt(wide, 2.5 * thin)
  expect_equal(dark(front = "lines", back = "lines", size = 9), thin)
  # surface3d() (persp3d's grid) and shade3d() follow the same rule.
  clear3d()
  surface3d(c(-1, 1), c(-1, 1), matrix(0, 2, 2), front = "lines", back = "lines", lit = FALSE)
  expect_equal(sum(snapshot_pixels("surface-width")[, , 1] < 128), thin)
  expect_equal(rglvtk:::face_width("lines", "filled"), "lwd")
  expect_equal(rglvtk:::face_width("lines", "points"), "size")
  expect_equal(rglvtk:::face_width("fill", "cull"), "size")
  expect_error(rglvtk:::face_width("wires", "fill"), "'front'")
})
