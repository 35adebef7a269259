# The generated ridgeline.v1 stubs: setup.py writes them here when the
# package is built; in a build tree they come from CMake's stub directory.
import pkgutil

__path__ = pkgutil.extend_path(__path__, __name__)
