"""Rebuild intersection.net.xml from the plain XML sources in src/:  python sumo_assets/build_net.py"""

from tsc_kit.scenario import build_net

if __name__ == "__main__":
    print(f"wrote {build_net()}")
