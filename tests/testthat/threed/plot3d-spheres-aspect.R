# plot3d(type = "s") of data with very different ranges: the spheres stay round in the
# scaled view, so their extent along the short axes is their radius over the scale, and
# aspect3d() settles the scale iteratively; the data fill the box, as in rgl.
set.seed(2)
x <- runif(30, 0, 100)
y <- runif(30)
z <- runif(30)
plot3d(x, y, z, type = "s", col = "red")
