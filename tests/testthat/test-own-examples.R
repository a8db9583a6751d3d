# rglvtk's own help pages: every exported function is documented with matching usage,
# and every page's examples run without an error, leave no file behind in the working
# directory and leave R able to open a device again. (test-rgl-examples.R runs rgl's
# examples; this runs ours, which the suite would otherwise never execute.)

test_that("every export is documented and its usage matches the code", {
  undocumented <- unlist(tools::undoc(package = "rglvtk"))
  expect(length(undocumented) == 0L, paste("undocumented:", paste(undocumented, collapse = ", ")))
  mismatches <- tools::codoc(package = "rglvtk")
  expect(length(mismatches) == 0L, paste(capture.output(print(mismatches)),
                                         collapse = "\n"))
})

own_rd <- tools::Rd_db("rglvtk")
# Pages that describe a generic or the package and whose methods carry the examples.
pages_without_examples <- c("plot3d.Rd", "persp3d.Rd", "rglvtk-package.Rd")

test_that("every help page has examples, except the generics' and the package's", {
  has_examples <- vapply(own_rd, function(rd) {
    any(vapply(rd, function(section) identical(attr(section, "Rd_tag"), "\\examples"),
               logical(1)))
  }, logical(1))
  expect_setequal(names(own_rd)[!has_examples], pages_without_examples)
})

run_own_example <- function(rd) {
  code <- tempfile(fileext = ".R")
  on.exit(unlink(code))
  tools::Rd2ex(rd, code)
  work <- tempfile("rglvtk-example-")
  dir.create(work)
  old <- setwd(work)
  on.exit({
    setwd(old)
    unlink(work, recursive = TRUE)
  }, add = TRUE)
  error <- tryCatch({
    # Output and messages of the examples are not what is tested here.
    utils::capture.output(sys.source(code, envir = new.env(parent = globalenv()),
                                     keep.source = FALSE))
    NULL
  }, error = function(e) conditionMessage(e))
  close_all()
  list(error = error, left = list.files(work, all.files = TRUE, no.. = TRUE))
}

for (page in setdiff(sort(names(own_rd)), pages_without_examples)) {
  test_that(sprintf("the examples of ?%s run", sub("\\.Rd$", "", page)), {
    result <- run_own_example(own_rd[[page]])
    expect(is.null(result$error), sprintf("%s: %s", page, paste(result$error)))
    expect(length(result$left) == 0L, sprintf(
      "%s left %s in the working directory", page, paste(result$left, collapse = ", ")))
    id <- rgl.open(offscreen = TRUE)
    expect_true(id %in% rgl.dev.list())
    rgl.close()
  })
}
