library(testthat)
library(rglvtk)

test_check("rglvtk")
