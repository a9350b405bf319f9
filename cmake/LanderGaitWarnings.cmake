# One place for the project's warning flags; applied to every target of ours.
function(landergait_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()
