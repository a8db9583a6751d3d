# rgl 1.x's tags: the material's `tag` stored with each object, tagged3d(), ids3d(tags =
# TRUE), pop3d(tag = ), the high-level functions passing `tag` on, and the functions that
# take `tags` in place of `ids` (exporters, addToSubscene3d). The expected tables are
# rgl 1.0.1's, printed by it for the same calls.

local_tag_device <- function(env = parent.frame()) {
  id <- open3d(windowRect = c(0, 0, 128, 128), offscreen = TRUE)
  withr::defer(if (id %in% rglvtk:::rglvtk_device_ids()) close3d(id), envir = env)
  id
}

test_that("every *3d and rgl.* shape keeps the tag it was drawn with", {
  local_tag_device()
  ids <- c(points = points3d(1:3, 1:3, 1:3, tag = "p"),
           lines = lines3d(1:3, 3:1, 1:3),
           spheres = spheres3d(0, 0, 0, radius = 0.5, tag = "s"),
           text = text3d(1, 1, 1, "a", tag = "t"),
           surface = surface3d(1:2, 1:2, matrix(1:4, 2), tag = "surf"),
           classic = rgl.points(1, 2, 3, tag = "c"),
           quads = quads3d(c(0, 1, 1, 0), c(0, 0, 1, 1), 0, tag = "q"),
           bbox = bbox3d(tag = "box"))
  got <- ids3d("all", tags = TRUE)
  expect_named(got, c("id", "type", "tag"))
  expect_equal(got$tag[match(ids, got$id)], c("p", "", "s", "t", "surf", "c", "q", "box"))
  # Lights, subscenes and (as in rgl) the background carry none.
  bg3d("red", tag = "bg")
  got <- ids3d("all", tags = TRUE)
  expect_equal(unique(got$tag[got$type %in% c("light", "background", "subscene")]), "")
  # Without tags = TRUE, the table is as before.
  expect_named(ids3d(), c("id", "type"))
})

test_that("material3d(tag = ) tags what follows, and a call's tag wins this once", {
  local_tag_device()
  old <- material3d(tag = "m")
  a <- points3d(1, 1, 1)
  b <- points3d(2, 2, 2, tag = "own")
  expect_equal(material3d("tag"), "m")
  material3d(old)
  c <- points3d(3, 3, 3)
  expect_equal(tagged3d(ids = c(a, b, c)), c("m", "own", ""))
})

test_that("tagged3d() translates tags to ids and ids to tags, as rgl", {
  local_tag_device()
  set.seed(1)
  x <- rnorm(10)
  p <- plot3d(x, x, x, type = "s", tag = "plot")
  l <- lines3d(x, x, x)
  # rgl 1.0.1 tags the spheres, the three axis labels and the bbox decoration (rgl
  # calls the labels "text", rglvtk "texts").
  all <- ids3d("all", tags = TRUE)
  tagged <- all[all$tag == "plot", ]
  expect_equal(sort(tagged$type), sort(c("spheres", "texts", "texts", "texts", "bboxdeco")))
  expect_equal(tagged3d("plot"), tagged$id)
  expect_true(p[["data"]] %in% tagged3d("plot"))
  expect_false(l %in% tagged3d("plot"))
  expect_equal(tagged3d(ids = c(p[["data"]], 99999)), c("plot", NA))
  full <- tagged3d("plot", full = TRUE)
  expect_named(full, c("id", "type", "tag"))
  expect_equal(full$id, tagged$id)
  expect_equal(tagged3d(c("plot", "none")), tagged$id)
  expect_length(tagged3d("none"), 0)
  expect_null(tagged3d(tags = NULL))
  expect_error(tagged3d(), "'tags'")
  expect_error(tagged3d("plot", ids = 1), "'ids'")
  expect_error(tagged3d("plot", full = NA), "'full'")
})

test_that("pop3d(tag = ) removes the tagged shapes and decorations, nothing else", {
  local_tag_device()
  plot3d(1:5, 1:5, 1:5, tag = "plot")
  keep <- lines3d(1:5, 5:1, 1:5, tag = "keep")
  untagged <- points3d(0, 0, 0)
  before <- ids3d("all", tags = TRUE)
  expect_error(pop3d(id = keep, tag = "plot"), "'tag'")
  expect_error(pop3d(tag = NA_character_), "'tag'")
  expect_equal(ids3d("all", tags = TRUE), before)
  # type = "shapes" (the default) leaves the decoration, as rgl.
  pop3d(tag = "plot")
  left <- ids3d("all", tags = TRUE)
  expect_equal(left$type[left$tag == "plot"], "bboxdeco")
  pop3d("bboxdeco", tag = "plot")
  left <- ids3d("all", tags = TRUE)
  expect_false("plot" %in% left$tag)
  expect_true(all(c(keep, untagged) %in% left$id))
  expect_silent(pop3d(tag = "absent"))
})

test_that("a bad tag is an error naming it, and nothing is drawn", {
  local_tag_device()
  n <- nrow(ids3d())
  expect_error(points3d(1, 1, 1, tag = c("a", "b")), "'tag'")
  expect_error(points3d(1, 1, 1, tag = NA), "'tag'")
  expect_error(rgl.spheres(0, 0, 0, 1, tag = NULL), "'tag'")
  expect_error(material3d(tag = 1:2), "'tag'")
  expect_error(plot3d(1:3, 1:3, 1:3, tag = c("a", "b")), "'tag'")
  expect_equal(nrow(ids3d()), n)
  expect_equal(material3d("tag"), "")
  expect_error(ids3d(tags = NA), "'tags'")
  # A number is a tag as rgl makes it: as.character().
  id <- points3d(1, 1, 1, tag = 7)
  expect_equal(tagged3d(ids = id), "7")
})

test_that("persp3d(), decorate3d() and the exporters take tags", {
  local_tag_device()
  z <- outer(1:4, 1:4)
  persp3d(1:4, 1:4, z, col = "red", tag = "surface")
  expect_true(all(c("surface", "bboxdeco") %in% ids3d("all", tags = TRUE)$type))
  expect_true("surface" %in% ids3d("all", tags = TRUE)$type[ids3d("all", tags = TRUE)$tag ==
                                                                 "surface"])
  decorate3d(main = "title", tag = "deco")
  expect_true(length(tagged3d("deco")) >= 1)
  points3d(c(0, 5), c(0, 5), c(0, 20), tag = "pts")
  all_obj <- tempfile(fileext = ".obj")
  pts_obj <- tempfile(fileext = ".obj")
  writeOBJ(all_obj)
  writeOBJ(pts_obj, tags = "pts", pointsAsPoints = TRUE)
  pts <- readLines(pts_obj)
  # Only the two points: no faces of the surface.
  expect_equal(sum(grepl("^v ", pts)), 2)
  expect_false(any(grepl("^f ", pts)))
  expect_true(any(grepl("^f ", readLines(all_obj))))
  expect_error(writeOBJ(pts_obj, tags = "none"), "'tags'")
  expect_error(writeOBJ(pts_obj, ids = 1, tags = "pts"), "'tags'")
  ply <- tempfile(fileext = ".ply")
  writePLY(ply, tags = "surface", format = "ascii")
  expect_true(file.size(ply) > 0)
})

test_that("addToSubscene3d() and delFromSubscene3d() take tags in place of ids", {
  local_tag_device()
  a <- points3d(1:3, 1:3, 1:3, tag = "a")
  b <- points3d(3:1, 1:3, 1:3, tag = "b")
  root <- currentSubscene3d()
  sub <- newSubscene3d(newviewport = c(0, 0, 64, 64), copyShapes = FALSE)
  addToSubscene3d(tags = "a", subscene = sub)
  expect_true(a %in% ids3d(subscene = sub)$id)
  expect_false(b %in% ids3d(subscene = sub)$id)
  delFromSubscene3d(tags = "a", subscene = sub)
  expect_false(a %in% ids3d(subscene = sub)$id)
  expect_error(addToSubscene3d(a, tags = "a", subscene = sub), "'tags'")
  useSubscene3d(root)
})

test_that("glTF files keep each shape's tag in its node's extras", {
  local_tag_device()
  points3d(1:3, 1:3, 1:3, tag = "pts")
  spheres3d(0, 0, 0, radius = 0.5)
  f <- tempfile(fileext = ".gltf")
  writeGLTF(f)
  g <- jsonlite::fromJSON(f, simplifyVector = FALSE)
  shapes <- Filter(function(n) !is.null(n$extras$type), g$nodes)
  tags <- vapply(shapes, function(n) if (is.null(n$extras$tag)) "" else n$extras$tag, "")
  types <- vapply(shapes, function(n) n$extras$type, "")
  expect_equal(tags[types == "points"], "pts")
  expect_equal(tags[types == "spheres"], "")
})

test_that("VTK multiblock files keep a tagged shape's tag in its block's field data", {
  local_tag_device()
  points3d(1:3, 1:3, 1:3, tag = "pts")
  lines3d(1:3, 3:1, 1:3)
  f <- tempfile(fileext = ".vtm")
  writeVTK(f)
  blocks <- list.files(sub("\\.vtm$", "", f), full.names = TRUE, recursive = TRUE)
  xml <- unlist(lapply(blocks, readLines))
  expect_equal(sum(grepl('Name="tag"', xml)), 1)
})
