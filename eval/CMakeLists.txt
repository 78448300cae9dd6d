# eval/: no targets yet (see the open issues); AUTOLAND_BUILD_EVAL stays OFF by default until then.
message(STATUS "autoland: eval/ has no targets yet")
