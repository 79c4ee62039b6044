"""Prints where `cmake --install` puts the rubdyn package for install prefix sys.argv[1]: the
interpreter's own site-packages layout under that prefix. Debian's python3 installs into
<prefix>/lib/python3.X/dist-packages, and has /usr/local/lib/python3.X/dist-packages on its path,
so the default prefix /usr/local needs no PYTHONPATH."""

import os
import sys
import sysconfig

prefix = sys.argv[1]
default = sysconfig.get_path("platlib")
base = sysconfig.get_config_var("platbase")
for root in (os.path.join(base, "local"), base):
    if default.startswith(root + os.sep):
        print(os.path.join(prefix, os.path.relpath(default, root)))
        break
else:
    print(sysconfig.get_path("platlib", "posix_prefix", {"platbase": prefix, "base": prefix}))
