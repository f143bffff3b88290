"""The application: lesson discovery, the build (parallel, cached, atomic), the gallery, the
walkthroughs, ``bsviz doctor`` and the command line."""
