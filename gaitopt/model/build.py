"""Write the MJCF of the H1922-like model (gaitopt.model.h1922) to standard output::

    python -m gaitopt.model.build > models/h1922.xml
    python -m gaitopt.model.build muscles=rigid contact=mujoco activation=hyfydy
"""

import sys

from gaitopt.model.h1922 import build_xml

if __name__ == "__main__":
    sys.stdout.write(build_xml(**dict(a.split("=", 1) for a in sys.argv[1:])))
