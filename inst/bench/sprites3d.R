# 3D sprites (sprites3d(shapes = )): the first render and renders after a turn of the
# view (the copies placed again on the CPU), for n sprites of a mesh of v vertices.
# Run: Rscript inst/bench/sprites3d.R   (medians of 5, milliseconds)
library(rglvtk)
options(rglvtk.display = "private")
time_ms <- function(expr) 1000 * system.time(expr)[["elapsed"]]
shapes <- list(tetrahedron = tetrahedron3d(),
               sphere162 = addNormals(subdivision3d(icosahedron3d(), 2)))
rows <- list()
for (name in names(shapes)) {
  for (n in c(10, 1000, 10000)) {
    open3d(windowRect = c(0, 0, 256, 256), offscreen = TRUE)
    set.seed(1)
    first <- time_ms({
      id <- shade3d(shapes[[name]], col = "orange")
      sprites3d(rnorm(n), rnorm(n), rnorm(n), radius = 0.05, shapes = id)
      rgl.snapshot(tempfile(fileext = ".png"))
    })
    turns <- vapply(1:5, function(k) time_ms({
      view3d(theta = 20 * k, phi = 15)
      rgl.snapshot(tempfile(fileext = ".png"))
    }), 0)
    same <- vapply(1:5, function(k) time_ms(rgl.snapshot(tempfile(fileext = ".png"))), 0)
    v <- rgl.scene()$shapes$vertices
    rows[[length(rows) + 1]] <- data.frame(shape = name, sprites = n, vertices = sum(v),
                                           first = round(first), turned = round(median(turns)),
                                           unchanged = round(median(same)))
    close3d()
  }
}
print(do.call(rbind, rows), row.names = FALSE)
