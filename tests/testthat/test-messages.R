test_that("VTK warnings and errors reach R as warnings after the call", {
  expect_warning(rglvtk:::vtk_call(rglvtk:::rglvtk_test_vtk_message, "something odd", FALSE),
                 "VTK warning: something odd")
  expect_warning(rglvtk:::vtk_call(rglvtk:::rglvtk_test_vtk_message, "it broke", TRUE),
                 "VTK error: it broke")
  # The queue is drained: nothing is raised twice.
  expect_length(rglvtk:::rglvtk_messages(), 0)
})

test_that("a flood of VTK messages is capped", {
  for (i in 1:200) rglvtk:::rglvtk_test_vtk_message(paste("message", i), FALSE)
  msgs <- rglvtk:::rglvtk_messages()
  expect_lte(length(msgs), 51)
  expect_match(msgs[length(msgs)], "further VTK messages were dropped")
})
