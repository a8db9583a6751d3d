# Small rgl exports: GramSchmidt(), the lists of material and par3d names, asRow()
# and the pipe.

test_that("GramSchmidt() gives rgl's orthonormal rows, in the precedence asked for", {
  A <- matrix(c(2, 0, 0,  1, 1, 0,  1, 1, 1), 3, 3, byrow = TRUE)
  g <- GramSchmidt(A[1, ], A[2, ], A[3, ])
  expect_equal(unname(g), unname(rexports_rgl$gs), tolerance = 1e-12)
  expect_equal(g %*% t(g), diag(3), ignore_attr = TRUE, tolerance = 1e-12)
  expect_equal(unname(g), diag(3))
  g2 <- GramSchmidt(A[1, ], A[2, ], A[3, ], order = c(2, 1, 3))
  expect_equal(unname(g2), unname(rexports_rgl$gs_order), tolerance = 1e-12)
  expect_equal(unname(g2[2, ]), c(1, 1, 0) / sqrt(2))   # the row that comes first
  # Rank 2: the vanished row becomes the cross product.
  g3 <- GramSchmidt(c(1, 0, 0), c(2, 0, 0), c(0, 1, 1))
  expect_equal(unname(g3), unname(rexports_rgl$gs_rank2), tolerance = 1e-12)
  expect_equal(abs(det(g3)), 1)
})

test_that("GramSchmidt() names a bad argument", {
  expect_error(GramSchmidt(1:2, 1:3, 1:3), "'v1' must be 3 finite numbers")
  expect_error(GramSchmidt(1:3, c(1, NA, 1), 1:3), "'v2'")
  expect_error(GramSchmidt(1:3, 3:1, c(1, 0, 0), order = c(1, 1, 2)), "'order' must be a permutation")
})

test_that("the name lists are what material3d() and par3d() have, and rgl's", {
  dev <- local_device_tools()
  expect_setequal(rgl.material.names, names(material3d()))
  expect_identical(rgl.material.readonly, "isTransparent")
  expect_setequal(rgl.par3d.names, names(par3d()))
  expect_setequal(rgl.par3d.readonly, setdiff(names(par3d()), names(par3d(no.readonly = TRUE))))
  # rgl 1.0.1's lists: the same but for material3d()'s texmode, which rgl lacks.
  expect_setequal(setdiff(rgl.material.names, rexports_rgl$material_names), "texmode")
  expect_length(setdiff(rexports_rgl$material_names, rgl.material.names), 0)
  expect_identical(rgl.material.readonly, rexports_rgl$material_readonly)
  expect_identical(rgl.par3d.names, rexports_rgl$par3d_names)
  expect_identical(rgl.par3d.readonly, rexports_rgl$par3d_readonly)
})

test_that("asRow() lays out objects: a column, then the last ones in a row", {
  row <- asRow("a", "b", "c", last = 2, colsize = c(2, 1), height = 50)
  expect_s3_class(row, "rglvtkRow")
  html <- as.character(htmltools::renderTags(row)$html)
  expect_match(html, "flex-direction: column")
  expect_match(html, "height: 50px")
  expect_match(html, "flex: 2 1 0.*b.*flex: 1 1 0.*c")
  expect_false(grepl("flex: [0-9.]+ 1 0;[^>]*>\\s*<span>a", html))
  # Laid out again from its own result, all in one row.
  again <- asRow(row)
  html2 <- as.character(htmltools::renderTags(again)$html)
  expect_equal(lengths(regmatches(html2, gregexpr("flex: 1 1 0", html2))), 3L)
  expect_error(asRow("a", last = 3), "'last' must be between 0 and 1")
  expect_error(asRow("a", colsize = -1), "'colsize' must be positive")
  expect_error(asRow(), "'...' must hold at least one object")
})

test_that("the pipe is magrittr's", {
  expect_identical(`%>%`, magrittr::`%>%`)
  expect_equal(c(1, 4, 9) %>% sqrt(), c(1, 2, 3))
})
