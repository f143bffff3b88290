"""The mathematics: knot vectors, basis functions, Bézier and B-spline curves, NURBS, polar form,
knot intervals, fitting and surfaces. numpy and scipy only; nothing here draws."""
