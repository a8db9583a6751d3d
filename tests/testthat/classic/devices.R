# After rgl 0.68 to 0.92 R/device.R and R/scene.R, and man/rgl.bringtotop.Rd (0.7x):
# device and scene bookkeeping on the device the harness opened: three shapes, one of
# them removed by id and one by rgl.pop(), a light replaced.
# Exercises: rgl.cur(); rgl.set(which, silent = TRUE) (0.79); rgl.bringtotop();
# rgl.ids() and its id column (0.68); rgl.pop(id =) (0.68) and rgl.pop(); rgl.pop(type =
# "lights") then a new rgl.light; rgl.bg(color = "white").

dev <- rgl.cur()
stopifnot(dev > 0)
rgl.set(dev, silent = TRUE)
rgl.bringtotop()
rgl.clear()
rgl.bg(color = "white")
rgl.spheres(c(-1, 1), c(0, 0), c(0, 0), radius = 0.8, color = c("red", "blue"))
rgl.quads(c(-2, 2, 2, -2), c(-1, -1, 1, 1), rep(-1, 4), color = "green")
rgl.points(c(-2, 2), c(1.5, 1.5), c(0, 0), color = "black", size = 8)
ids <- rgl.ids()
stopifnot(length(ids$id) == 3)
rgl.pop(id = ids$id[2])   # the green quad
rgl.pop()                 # the points, the last shape
stopifnot(length(rgl.ids()$id) == 1)
rgl.pop(type = "lights")
rgl.light(theta = 45, phi = 30)
