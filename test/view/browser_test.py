#!/usr/bin/env python3
"""hallux-view's page in a real browser (headless Chromium through Selenium
and chromedriver, Debian's chromium, chromium-driver, python3-selenium,
python3-pil).

Walks the toe and the flat model for a few seconds (hallux-walk), writes the
page (hallux-view), opens it from file:// and checks: it loads with no
console error and fetches nothing; screenshots of the scene at two times are
not blank and differ; a click on the time slider moves the clock and the
robots (the pelvis read from the page's scene graph, and at the end of the
slider equal to the walk's final state); a click on a plot moves the clock;
step and heel-strike buttons land on frames and heel strikes; the layout
switch works.  Screenshots are kept in --out.  Exit 77 (ctest: skipped) when
the browser or its driver is missing.  Every wait has a timeout.
"""
import argparse
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

SKIP = 77


def skip(why):
    print('SKIP: ' + why)
    sys.exit(SKIP)


def need_browser():
    try:
        import selenium  # noqa: F401
        import PIL  # noqa: F401
    except ImportError as e:
        skip('%s (install python3-selenium python3-pil; tools/install-deps.sh does)' % e)
    for exe in ('chromium', 'chromedriver'):
        if not shutil.which(exe):
            skip('%s not found (install chromium chromium-driver; tools/install-deps.sh does)' % exe)


def run(cmd, timeout):
    print('+ ' + ' '.join(cmd), flush=True)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=timeout)
    sys.stdout.write(p.stdout)
    if p.returncode != 0:
        raise SystemExit('%s exited with %d' % (cmd[0], p.returncode))
    return p.stdout


def final_pelvis(path):
    # hallux-walk --final-state: "base_position x y z" among other lines.
    with open(path) as f:
        for line in f:
            parts = line.split()
            if parts and parts[0] == 'base_position':
                return [float(v) for v in parts[1:4]]
    raise SystemExit('no base_position in ' + path)


class Checks:
    def __init__(self):
        self.failed = []

    def expect(self, ok, what):
        print(('ok    ' if ok else 'FAIL  ') + what, flush=True)
        if not ok:
            self.failed.append(what)


def browser(user_dir):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.remote.remote_connection import RemoteConnection
    RemoteConnection.set_timeout(60)  # no driver command may hang (its default waits forever)
    o = webdriver.ChromeOptions()
    o.binary_location = shutil.which('chromium')
    # As root Chromium needs --no-sandbox; the network switches keep it from
    # waiting on a closed network; SwiftShader gives WebGL without a GPU; a
    # container's small /dev/shm must not crash it.
    for a in ('--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
              '--disable-background-networking', '--disable-component-update', '--disable-sync',
              '--disable-default-apps', '--disable-extensions', '--disable-dev-shm-usage',
              '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--window-size=1280,1000',
              '--user-data-dir=' + user_dir):
        o.add_argument(a)
    o.set_capability('goog:loggingPrefs', {'browser': 'ALL', 'performance': 'ALL'})
    d = webdriver.Chrome(service=Service(shutil.which('chromedriver')), options=o)
    d.set_page_load_timeout(90)
    d.set_script_timeout(30)
    return d


def image_stats(png):
    from PIL import Image, ImageStat
    im = Image.open(io.BytesIO(png)).convert('RGB')
    colours = len(set(im.quantize(colors=256).getdata()))
    spread = max(ImageStat.Stat(im).stddev)
    return im, colours, spread


def changed_fraction(a, b):
    from PIL import ImageChops
    diff = ImageChops.difference(a, b).convert('L').point(lambda v: 255 if v > 24 else 0)
    return sum(1 for v in diff.getdata() if v) / float(a.width * a.height)


def wait_for(d, script, timeout, what):
    from selenium.webdriver.support.ui import WebDriverWait
    return WebDriverWait(d, timeout, poll_frequency=0.2).until(lambda drv: drv.execute_script(script), what)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--walk', required=True, help='hallux-walk')
    ap.add_argument('--view', required=True, help='hallux-view')
    ap.add_argument('--out', required=True, help='directory for logs, page and screenshots')
    ap.add_argument('--duration', type=float, default=3.0, help='simulated s of each walk')
    args = ap.parse_args()
    need_browser()
    os.makedirs(args.out, exist_ok=True)
    logs, finals = {}, {}
    for model in ('toe', 'flat'):
        logs[model] = os.path.join(args.out, model + '.lcmlog')
        finals[model] = os.path.join(args.out, model + '-final.txt')
        run([args.walk, '--model', model, '--duration', str(args.duration), '--log', logs[model],
             '--final-state', finals[model]], timeout=240)
    page = os.path.join(args.out, 'walks.html')
    run([args.view, '--toe', logs['toe'], '--flat', logs['flat'], '--out', page], timeout=120)

    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    c = Checks()
    user_dir = tempfile.mkdtemp(prefix='hallux-view-chromium-')
    d = None
    try:
        t_start = time.time()
        d = browser(user_dir)
        d.get('file://' + os.path.abspath(page))
        wait_for(d, 'return window.halluxView !== undefined', 60, 'the page never set window.halluxView')
        print('page up in %.1f s' % (time.time() - t_start))
        view = 'return window.halluxView.'
        c.expect(d.execute_script(view + 'ready') is True, 'page ready')
        c.expect(d.execute_script(view + 'errors') == [], 'no page errors: %s' % d.execute_script(view + 'errors'))
        c.expect(d.execute_script(view + 'labels') == ['toe', 'flat'], 'both walks in the page')
        t0, t1 = d.execute_script(view + 'range')
        rate = d.execute_script(view + 'rate')
        c.expect(t0 == 0 and abs(t1 - args.duration) < 0.01, 'clock spans the walks: %g..%g s' % (t0, t1))

        canvas = d.find_element(By.ID, 'scene')
        shots = []
        for t in (0.5, t1 - 0.2):
            d.execute_script(view + 'setTime(arguments[0])', t)
            png = canvas.screenshot_as_png
            name = os.path.join(args.out, 'scene-%.2fs.png' % t)
            with open(name, 'wb') as f:
                f.write(png)
            im, colours, spread = image_stats(png)
            print('screenshot %s: %dx%d, %d colours, spread %.1f' % (name, im.width, im.height, colours, spread))
            c.expect(im.width > 400 and im.height > 250, 'screenshot at %.2f s has the scene size' % t)
            c.expect(colours > 40 and spread > 12, 'screenshot at %.2f s is not blank' % t)
            shots.append(im)
        moved = changed_fraction(shots[0], shots[1])
        c.expect(moved > 0.01, 'the two screenshots differ (%.1f %% of pixels)' % (100 * moved))

        # The slider, clicked as a user would: the clock and the robots move.
        slider = d.find_element(By.ID, 'slider')
        d.execute_script(view + 'setTime(0)')
        before = d.execute_script(view + 'pelvis(0)')
        ActionChains(d).move_to_element_with_offset(slider, int(slider.size['width'] * 0.25), 0).click().perform()
        wait_for(d, view + 'time() > 0', 10, 'the slider click did not move the clock')
        t_click = d.execute_script(view + 'time()')
        after = d.execute_script(view + 'pelvis(0)')
        # Selenium's offsets are from the element's centre: this is 3/4 along.
        c.expect(abs(t_click - (t0 + 0.75 * (t1 - t0))) < 0.08 * (t1 - t0),
                 'slider click 3/4 along sets t = %.3f s' % t_click)
        c.expect(abs(after[0] - before[0]) > 0.01 or abs(after[2] - before[2]) > 0.003,
                 'slider moved the toe robot: pelvis %s -> %s' % (before, after))
        slider.send_keys(Keys.END)
        wait_for(d, view + 'time() >= %r' % (t1 - 1e-6), 10, 'End on the slider did not go to the end')
        # The final state is the plant one tick after the last logged state:
        # they differ by one tick's motion (< 1 mm at walking speed), a wrong
        # frame (10 ms: ~5 mm) or the other robot (cm) by more.
        for i, model in enumerate(('toe', 'flat')):
            want = final_pelvis(finals[model])
            got = d.execute_script(view + 'pelvis(%d)' % i)
            err = max(abs(a - b) for a, b in zip(got, want))
            c.expect(err < 2e-3, '%s pelvis at the slider end %s is the final state %s (%.2f mm)' % (
                model, got, want, 1e3 * err))
        c.expect(d.execute_script(view + 'pelvis(0)[0]') - before[0] > 0.05,
                 'the toe robot walked forward between the slider ends')

        # A click in a plot moves the clock there.
        plot = d.find_element(By.CSS_SELECTOR, 'canvas[data-plot="com_z"]')
        ActionChains(d).move_to_element_with_offset(plot, 0, 0).click().perform()
        t_plot = d.execute_script(view + 'time()')
        c.expect(abs(t_plot - 0.5 * (t0 + t1)) < 0.08 * (t1 - t0), 'plot click in the middle: t = %.3f s' % t_plot)

        # Step one frame, and jump to the next heel strike.
        d.execute_script(view + 'setTime(1.0)')
        d.find_element(By.ID, 'step-fwd').click()
        t_step = d.execute_script(view + 'time()')
        c.expect(abs(t_step - (1.0 + 1.0 / rate)) < 1e-6, 'one frame on from 1.0 s: %.4f s' % t_step)
        c.expect(abs(d.execute_script(view + 'frameTime(0)') - t_step) < 1e-9, 'the frame shown is the exact log time')
        d.execute_script(view + 'setTime(1.015)')  # between frames: 1.01 is shown
        d.find_element(By.ID, 'step-back').click()
        c.expect(abs(d.execute_script(view + 'time()') - 1.0) < 1e-6, 'one frame back from 1.015 s shows 1.00 s')
        strikes = d.execute_script(view + 'strikes')
        c.expect(len(strikes) >= 2, 'heel strikes found: %s' % strikes)
        d.execute_script(view + 'setTime(0)')
        d.find_element(By.ID, 'next-strike').click()
        c.expect(strikes and abs(d.execute_script(view + 'time()') - strikes[0]) < 1e-9, 'next heel strike')
        shown = [d.execute_script(view + 'frameTime(%d)' % i) for i in (0, 1)]
        c.expect(strikes and strikes[0] in shown, 'a robot shows its heel-strike state itself: %s' % shown)
        d.execute_script(view + 'setTime(arguments[0])', t1)
        d.find_element(By.ID, 'prev-strike').click()
        c.expect(strikes and abs(d.execute_script(view + 'time()') - strikes[-1]) < 1e-9, 'previous heel strike')

        # The renderer's views, and orbiting with the mouse, change the picture.
        d.execute_script(view + 'setTime(1.5)')
        side = image_stats(canvas.screenshot_as_png)[0]
        d.find_element(By.CSS_SELECTOR, 'button[data-view="front"]').click()
        front = image_stats(canvas.screenshot_as_png)[0]
        c.expect(changed_fraction(side, front) > 0.01, 'front view differs from the side view')
        ActionChains(d).move_to_element(canvas).click_and_hold().move_by_offset(120, 40).release().perform()
        orbited_png = canvas.screenshot_as_png
        with open(os.path.join(args.out, 'scene-orbited.png'), 'wb') as f:
            f.write(orbited_png)
        c.expect(changed_fraction(front, image_stats(orbited_png)[0]) > 0.01, 'a mouse drag orbits the camera')

        # Play for a moment, then pause.  At 0.1x a frame moves the clock by
        # at most 20 ms (the page's 0.2 s cap), so the end is 145 frames
        # away: the pause comes long before however slowly the browser draws
        # (software WebGL on a loaded machine: 2 frames/s; the test's
        # commands then wait for frames too, ~60 of them seen).
        from selenium.webdriver.support.ui import Select
        Select(d.find_element(By.ID, 'speed')).select_by_value('0.1')
        d.execute_script(view + 'setTime(0)')
        d.find_element(By.ID, 'play').click()
        wait_for(d, view + 'time() > 0.1', 60, 'playing did not advance')
        d.find_element(By.ID, 'play').click()
        c.expect(d.execute_script(view + 'playing()') is False, 'pause')
        t_paused = d.execute_script(view + 'time()')
        c.expect(0.1 < t_paused < t1, 'paused during the walk, at %.3f s' % t_paused)
        layout = d.execute_script(view + 'layout()')
        d.find_element(By.ID, 'layout').click()
        c.expect(d.execute_script(view + 'layout()') != layout, 'layout switch (%s -> %s)' % (
            layout, d.execute_script(view + 'layout()')))
        png = canvas.screenshot_as_png
        with open(os.path.join(args.out, 'scene-overlay.png'), 'wb') as f:
            f.write(png)
        _, colours, spread = image_stats(png)
        c.expect(colours > 40 and spread > 12, 'overlaid layout is not blank')
        with open(os.path.join(args.out, 'page.png'), 'wb') as f:
            f.write(d.get_screenshot_as_png())

        # Nothing logged as an error, nothing fetched from outside the file.
        severe = [e['message'] for e in d.get_log('browser') if e['level'] == 'SEVERE']
        c.expect(not severe, 'no console errors: %s' % severe)
        # (chrome:// and the like are the browser's own start page.)
        local = ('file', 'data', 'blob', 'about', 'chrome', 'chrome-extension', 'devtools')
        fetched = []
        for e in d.get_log('performance'):
            m = json.loads(e['message'])['message']
            if m.get('method') == 'Network.requestWillBeSent':
                url = m['params']['request']['url']
                if url.split(':', 1)[0] not in local:
                    fetched.append(url)
        c.expect(not fetched, 'the page fetched nothing: %s' % fetched)
    finally:
        if d is not None:
            d.quit()
        shutil.rmtree(user_dir, ignore_errors=True)
    if c.failed:
        print('%d check(s) failed' % len(c.failed))
        return 1
    print('all checks passed; screenshots in ' + args.out)
    return 0


if __name__ == '__main__':
    sys.exit(main())
