# vtk/DirectMapper: shapes' GL buffers filled straight from the model. The
# pictures must be the ones VTK's generic mapper draws of the same scenes
# (RGLVTK_DIRECT_UPLOAD=0), and the buffers must stay within their budget.

test_that("direct upload draws exactly what VTK's generic mapper draws", {
  for (name in names(direct_scenes)) {
    file <- render_direct_scene(name, tempfile(paste0(name, "-"), fileext = ".png"))
    generic <- withr::with_envvar(c(RGLVTK_DIRECT_UPLOAD = "0"), {
      render_direct_scene(name, tempfile(paste0(name, "-generic-"), fileext = ".png"))
    })
    got <- png::readPNG(file) * 255
    want <- png::readPNG(generic) * 255
    expect_equal(dim(got), dim(want), info = name)
    # The two mappers' vertex shaders light with the same model; their float
    # rounding may leave a pixel 1/255 apart (4 of 65536 for surface_500).
    off <- apply(abs(got - want), c(1, 2), max)
    expect_lte(max(off), 1, label = paste(name, "largest difference"))
    expect_lte(sum(off > 0), 8, label = paste(name, "pixels 1/255 apart"))
  }
})

test_that("points, lines and surfaces are drawn directly; culled outlines are not", {
  local_device(64, 64)
  rgl.points(rnorm(10), rnorm(10), rnorm(10))
  rgl.lines(rnorm(10), rnorm(10), rnorm(10))
  rgl.surface(1:5, 1:5, matrix(runif(25), 5))
  invisible(snapshot_pixels("direct-kinds"))
  expect_equal(rgl.scene()$pipeline$direct.shapes, 3)
  # Outlines of the front side only: VTK's mapper over cells culled on the CPU.
  rgl.surface(1:5, 1:5, matrix(runif(25), 5), front = "line", back = "cull")
  invisible(snapshot_pixels("direct-culled"))
  expect_equal(rgl.scene()$pipeline$direct.shapes, 3)
})

test_that("1e6 points take 12 bytes a point of GL buffers: floats, no index buffer", {
  local_device(64, 64)
  n <- 1e6
  rgl.points(rnorm(n), rnorm(n), rnorm(n))
  invisible(snapshot_pixels("direct-bytes"))
  expect_equal(rglvtk:::rglvtk_buffer_bytes(), 12 * n)
  # With colours: 4 more bytes a point, as the model holds them.
  rgl.clear()
  rgl.points(rnorm(n), rnorm(n), rnorm(n), color = rainbow(7))
  invisible(snapshot_pixels("direct-bytes-colours"))
  expect_equal(rglvtk:::rglvtk_buffer_bytes(), 16 * n)
})

test_that("a surface shares its vertices and draws one index list of triangles", {
  local_device(64, 64)
  nx <- 50
  rgl.surface(seq_len(nx), seq_len(nx), matrix(runif(nx * nx), nx), color = "red")
  invisible(snapshot_pixels("direct-surface-bytes"))
  vertices <- nx * nx
  triangles <- 2 * (nx - 1)^2
  # Positions and normals (lit) per node, three 32-bit indices a triangle.
  expect_equal(rglvtk:::rglvtk_buffer_bytes(), vertices * (12 + 12) + triangles * 3 * 4)
})

test_that("points 1e9 away from the origin land on the pixels they land on at the origin", {
  draw <- function(offset) {
    local_device(64, 64)
    rgl.bg(color = "black")
    s <- seq(0, 0.01, length.out = 6)
    rgl.points(offset + s, offset + s, offset + 0 * s, color = "white", size = 3, lit = FALSE)
    img <- snapshot_pixels("direct-offset")
    img[, , 1] > 128
  }
  at_origin <- draw(0)
  expect_gt(sum(at_origin), 20)
  for (offset in c(1e9, -3e11)) expect_equal(draw(offset), at_origin, info = offset)
})

test_that("the vector export still walks a directly drawn shape's cells", {
  local_device(64, 64)
  rgl.surface(1:4, 1:4, matrix(c(0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1), 4),
              color = "red", lit = FALSE)
  invisible(snapshot_pixels("direct-svg"))
  file <- tempfile(fileext = ".svg")
  rgl.postscript(file, fmt = "svg")
  svg <- readLines(file, warn = FALSE)
  # 9 quads, 18 triangles, in red.
  expect_gte(length(grep("polygon|path", svg)), 18)
  expect_true(any(grepl("#ff0000|rgb\\(255, ?0, ?0\\)|fill=\"#FF0000\"", svg, ignore.case = TRUE)))
})
