"""One version: the command's --version, the CMake package's version file and the Python
module's __version__ all say project(VERSION) of CMakeLists.txt."""

import re
import subprocess

import shipmotion


def test_the_command_the_package_and_the_module_agree(cli, build_dir, source_dir):
    project = re.search(r"project\(shipmotion VERSION (\d+\.\d+\.\d+)",
                        (source_dir / "CMakeLists.txt").read_text()).group(1)
    command = subprocess.run([str(cli), "--version"], capture_output=True, text=True, check=True)
    package = re.search(r'set\(PACKAGE_VERSION "([^"]+)"\)',
                        (build_dir / "shipmotionConfigVersion.cmake").read_text()).group(1)
    assert command.stdout == "shipmotion %s\n" % project
    assert package == project
    assert shipmotion.__version__ == project
    assert "## %s" % project in (source_dir / "CHANGELOG.md").read_text()
