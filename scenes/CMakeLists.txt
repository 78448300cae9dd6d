# scenes/: no targets yet (see the open issues); AUTOLAND_BUILD_SCENES stays OFF by default until then.
message(STATUS "autoland: scenes/ has no targets yet")
