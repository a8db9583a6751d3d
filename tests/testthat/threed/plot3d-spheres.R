# plot3d(type = "s"): spheres sized from the data's extent (size 3: 1/20 of the plot).
set.seed(3)
x <- rnorm(20)
y <- rnorm(20, sd = 2)
z <- rnorm(20)
plot3d(x, y, z, type = "s", col = "red", xlab = "X axis", ylab = "Y axis", zlab = "Z axis")
