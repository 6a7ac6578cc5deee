#!/usr/bin/python3
"""The browser client in a real browser (issue 19): Debian's chromium, headless, driven by
python3-selenium through /usr/bin/chromedriver, loads the page from `leme-cli serve`, steers
SunIrradiance.SunIrr_P_SolarConstant from the field tree and sees the value it typed come back in a
frame (reference: the value set, different from the baseline's 1361). Takes a screenshot.

usage: test_browser_client.py LEME_CLI SOURCE_DIR [SCREENSHOT.png]
Exits 77 (CTest's skip) with a message when chromium or chromedriver is absent."""

import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time

CHROMIUM = shutil.which("chromium")
DRIVER = "/usr/bin/chromedriver"
FIELD = "SunIrradiance.SunIrr_P_SolarConstant"


def skip(why):
    print("SKIP: " + why)
    sys.exit(77)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    cli, source = sys.argv[1], sys.argv[2]
    screenshot = sys.argv[3] if len(sys.argv) > 3 else None
    if not CHROMIUM or not os.access(DRIVER, os.X_OK):
        skip("chromium or chromedriver is not installed (apt-get install chromium chromium-driver)")
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
        from selenium.webdriver.common.action_chains import ActionChains
        from selenium.webdriver.common.by import By
        from selenium.webdriver.support.ui import WebDriverWait
    except ImportError:
        skip("python3-selenium is not installed")

    work = tempfile.mkdtemp(prefix="leme-browser-")
    token_file = os.path.join(work, "token")
    port = free_port()
    server = subprocess.Popen(
        [cli, "serve", os.path.join(source, "scenarios/baseline"), "--listen",
         f"127.0.0.1:{port}", "--token-file", token_file, "--mode", "realtime"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    driver = None
    try:
        banner = server.stdout.readline()
        match = re.search(r"(http://127\.0\.0\.1:\d+/\?token=\w+)", banner)
        assert match, "leme-cli serve said: " + banner + server.stderr.read()
        with open(token_file) as f:
            token = f.read().strip()
        assert oct(os.stat(token_file).st_mode & 0o777) == "0o600", "token file not 0600"
        assert match.group(1) == f"http://127.0.0.1:{port}/?token={token}"

        options = webdriver.ChromeOptions()
        options.binary_location = CHROMIUM
        for flag in ("--headless=new", "--no-sandbox", "--disable-gpu",
                     "--disable-dev-shm-usage", "--window-size=1280,900"):
            options.add_argument(flag)
        driver = webdriver.Chrome(service=Service(DRIVER), options=options)
        wait = WebDriverWait(driver, 30)
        driver.get(match.group(1) + "&name=selenium")
        wait.until(lambda d: "selenium" in d.find_element(By.ID, "connection").text)

        # Open the instance in the tree, wait for its live value, choose the field.
        summary = wait.until(lambda d: next(
            (s for s in d.find_elements(By.TAG_NAME, "summary") if s.text == "SunIrradiance"),
            None))
        summary.click()
        row = driver.find_element(By.CSS_SELECTOR, f'.field[data-path="{FIELD}"]')
        wait.until(lambda d: row.find_element(By.CLASS_NAME, "value").text == "1361")
        row.click()
        box = driver.find_element(By.ID, "steer-value")
        box.clear()
        box.send_keys("1234.5")
        driver.find_element(By.ID, "set").click()
        wait.until(lambda d: d.find_element(By.ID, "answer").text == f"applied: set {FIELD}")
        wait.until(lambda d: row.find_element(By.CLASS_NAME, "value").text == "1234.50")

        # A refusal shows the kernel's reason.
        box.clear()
        box.send_keys("[1,2]")
        driver.find_element(By.ID, "set").click()
        wait.until(lambda d: d.find_element(By.ID, "answer").text.startswith("refused: "))

        # The Sun pad: a drag right of centre forces the Sun direction to +x of the pad's
        # hemisphere (x = 0.5 of the radius, y = 0, z = sqrt(1 - 0.25)).
        for s in driver.find_elements(By.TAG_NAME, "summary"):
            if s.text == "Sun":
                s.click()
        sun = driver.find_element(By.CSS_SELECTOR, '.field[data-path="Sun.Sun_Y_Direction_J"]')
        pad = driver.find_element(By.ID, "sun-pad")
        ActionChains(driver).move_to_element_with_offset(pad, 0, 0).click_and_hold() \
            .move_by_offset(pad.size["width"] // 4, 0).release().perform()
        sun_value = sun.find_element(By.CLASS_NAME, "value")
        wait.until(lambda d: "forced" in sun_value.get_attribute("class"))
        x, y, z = (float(v) for v in sun_value.text.strip("[]").split(","))
        # A pixel or two of the pad's border off the quarter radius; a unit vector whatever.
        assert abs(x - 0.5) < 0.03 and abs(y) < 0.03, sun_value.text
        assert abs(x * x + y * y + z * z - 1) < 1e-4, sun_value.text

        # The body rate, plotted while it runs.
        for s in driver.find_elements(By.TAG_NAME, "summary"):
            if s.text == "SCDynamics":
                s.click()
        driver.find_element(By.CSS_SELECTOR,
                            '.field[data-path="SCDynamics.SCDyn_Y_Rate_B"]').click()
        driver.find_element(By.ID, "plot-add").click()
        driver.find_element(By.ID, "run").click()
        wait.until(lambda d: d.find_element(By.ID, "state").text == "executing")
        time.sleep(4)  # four seconds of frames in the plot and the clock
        if screenshot:
            driver.save_screenshot(screenshot)
        print("ok: set through the browser, seen in a frame:",
              row.find_element(By.CLASS_NAME, "value").text)
        return 0
    finally:
        if driver:
            driver.quit()
        server.terminate()
        try:
            server.wait(10)
        except subprocess.TimeoutExpired:
            server.kill()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
