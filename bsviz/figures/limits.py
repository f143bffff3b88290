"""The limits of the ``view`` schema (:mod:`bsviz.figures.config`): each is checked before
the work it bounds is allocated, with a one-line error naming it and how to lower the request."""

MAX_DEGREE = 10  #: degree_t, degree_u
MAX_KNOTS = 1000  #: knots per knot vector
MAX_POINTS = 1000  #: control points of a curve, samples of a curvefit
MAX_NET_POINTS = 2500  #: control points of all patches of a surface (50 × 50)
MAX_PATCHES = 64  #: patches of a multi-patch surface
MAX_BASIS_VALUES = 2_000_000  #: basis: evaluation samples × basis functions
MAX_BASIS_FUNCTIONS = 200  #: basis: functions on one graph (each a line and a legend entry)
MAX_CURVE_SAMPLES = 200_000  #: curve, curvefit: evaluation samples
MAX_GRID_POINTS = 20_000  #: surface: evaluation points of all patches
MAX_TICKS = 50  #: entries of xticks, yticks, zticks
MAX_TEXT = 200  #: characters of title and axis labels
MAX_NAME = 100  #: characters of name (it becomes a file name)
MAX_NESTING = 8  #: levels of JSON lists and objects (a surface needs 5)
MAX_UNKNOWN_SHOWN = 5  #: unknown keys named in the one warning line about them
MAX_NBI = {"surface": 8}  #: nbi: 2^nbi intervals per knot span; 10 for the other classes
CURVE_NBI = 10

COLOR_NAMES = frozenset(
    """
    aliceblue alizarincrimson antiquewhite aquamarine aureolineyellow azure banana beige
    bisque black blanchedalmond blue blueviolet brick brown brownmadder brownochre burlywood
    burntsienna burntumber cadetblue cadmiumlemon cadmiumorange cadmiumyellow carrot
    cerulean chartreuse chocolate chromeoxidegreen cinnabargreen cobalt cobaltgreen coldgrey
    coral cornflowerblue cornsilk crimson cyan darkblue darkcyan darkgoldenrod darkgray
    darkgreen darkkhaki darkmagenta darkolivegreen darkorange darkorchid darkred darksalmon
    darkseagreen darkslateblue darkslategray darkturquoise darkviolet deepcadmiumred
    deepcobaltviolet deepnaplesyellow deepochre deeppink deepskyblue dimgray dodgerblue
    eggshell emeraldgreen englishred firebrick flesh fleshochre floralwhite forestgreen
    gainsboro geraniumlake ghostwhite gold goldenrod goldochre gray green greenishumber
    greenyellow honeydew hotpink indianred indigo ivory ivoryblack khaki lampblack lavender
    lavenderblush lawngreen lemonchiffon lightblue lightcadmiumred lightcadmiumyellow
    lightcoral lightcyan lightgoldenrodyellow lightgray lightgreen lightpink lightsalmon
    lightseagreen lightskyblue lightslateblue lightslategray lightsteelblue lightviridian
    lightyellow lime limegreen linen madderlakedeep magenta manganeseblue maroon marsorange
    marsyellow mediumaquamarine mediumblue mediumorchid mediumpurple mediumseagreen
    mediumslateblue mediumspringgreen mediumturquoise mediumvioletred melon midnightblue
    mint mintcream mistyrose moccasin navajowhite navy oldlace olive olivedrab orange
    orangered orchid palegoldenrod palegreen paleturquoise palevioletred papayawhip
    paraviewbackground paraviewbackgroundwarm peachpuff peacock permanentgreen
    permanentredviolet peru pink plum powderblue purple raspberry rawsienna rawumber
    rebeccapurple red rosemadder rosybrown royalblue saddlebrown salmon sandybrown sapgreen
    seagreen seashell sepia sienna silver skyblue slateblue slategray snow springgreen
    steelblue tab:blue tab:brown tab:cyan tab:gray tab:green tab:olive tab:orange tab:pink
    tab:purple tab:red tan teal terreverte thistle titaniumwhite tomato turquoise
    turquoiseblue ultramarine ultramarineviolet vandykebrown venetianred violet violetred
    warmgrey wheat white whitesmoke yellow yellowgreen yellowochre zincwhite
    """.split()
)
