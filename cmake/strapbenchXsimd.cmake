# Finds xsimd and repairs Debian's package of it, whose exported target lists a library `xtl` in its
# INTERFACE_LINK_LIBRARIES that the package does not provide (xsimd itself is header-only and needs no xtl).
# This is the one place that knows about it; the installed strapbenchConfig.cmake includes it too.
find_package(xsimd 8 REQUIRED CONFIG)
if(TARGET xsimd AND NOT TARGET xtl)
  get_target_property(_sb_xsimd_libs xsimd INTERFACE_LINK_LIBRARIES)
  if(_sb_xsimd_libs)
    list(REMOVE_ITEM _sb_xsimd_libs xtl)
    set_target_properties(xsimd PROPERTIES INTERFACE_LINK_LIBRARIES "${_sb_xsimd_libs}")
  endif()
  unset(_sb_xsimd_libs)
endif()
