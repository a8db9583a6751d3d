# surface3d(x, y, z) with z heights: rgl's argument order, z up.
x <- seq(-2, 2, length.out = 25)
y <- seq(-2, 2, length.out = 25)
z <- outer(x, y, function(x, y) exp(-(x^2 + y^2)) * 1.5)
cols <- grDevices::hcl.colors(20)[cut(z, 20)]
surface3d(x, y, z, color = cols)
