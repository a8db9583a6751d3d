# An open box (two faces removed) and its boundary, sorted.
x <- cube3d(col = "blue")
x$ib <- x$ib[, -(1:2)]
b <- getBoundary3d(x, sorted = TRUE, col = "black", lwd = 3)
shade3d(x, alpha = 0.3)
shade3d(b)
