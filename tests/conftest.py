import os

import matplotlib

matplotlib.use("Agg")
os.environ.setdefault("TSC_KIT_FAST", "1")
