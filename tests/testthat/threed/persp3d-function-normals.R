# persp3d.function() with its normal and texcoords functions: the normals of a flatter
# paraboloid than the one drawn (so the shading shows they are the given ones), and
# texture coordinates that repeat a checker twice across the grid.
f <- function(x, y) x^2 + y^2
checker <- tempfile(fileext = ".png")
cells <- 0.2 + 0.8 * (outer(1:8, 1:8, "+") %% 2)
png::writePNG(array(cells, c(8, 8, 3)), checker)
persp3d(f, xlim = c(-1, 1), ylim = c(-1, 1), n = 25, col = "white", lit = TRUE,
        normal = function(x, y) cbind(-0.5 * x, -0.5 * y, 1),
        texcoords = function(x, y) cbind(x + 1, y + 1), texture = checker, axes = FALSE,
        box = FALSE)
