package org.tafbm.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.geom.Envelope;
import org.tafbm.cli.render.Building;
import org.tafbm.cli.render.DemoPage;
import org.tafbm.morph.TafbmMorpher;
import org.tafbm.scale.ScaleMapping;

/**
 * Opens the demo page in a real headless Chromium and shows that the slider changes what is drawn: screenshots
 * at {@code ?g=0.1} and {@code ?g=0.9} differ where the buildings are, and only there on the map.
 */
class DemoPageChromiumTest {
    private static final Path CHROMIUM = Path.of("/usr/bin/chromium");

    @TempDir
    Path dir;

    @Test
    void movingTheSliderRedrawsTheBuildings() throws Exception {
        Assumptions.assumeTrue(Files.isExecutable(CHROMIUM),
                "skipped: /usr/bin/chromium is missing (Debian package 'chromium'; .ci/run installs it)");
        PrintWriter quiet = new PrintWriter(new StringWriter());
        List<Building> all = Scenes.plan(Scenes.rows(null), new TafbmMorpher(), quiet, "test", "bundled pairs");
        List<Building> chosen = Scenes.choose(all, null, null, 40, "bundled pairs");
        DemoPage page = new DemoPage(chosen, ScaleMapping.linear(10000, 50000), 101, "test page", "test data");
        Path html = dir.resolve("index.html");
        Files.writeString(html, page.html(), StandardCharsets.UTF_8);

        BufferedImage near = screenshot(html, "?g=0.9", "near.png");
        BufferedImage far = screenshot(html, "?g=0.1", "far.png");
        assertThat(near.getWidth()).isEqualTo(far.getWidth());

        List<Envelope> boxes = new ArrayList<>();
        for (Building b : chosen) {
            Envelope e = page.pixelBox(b.extent());
            e.expandBy(3);
            boxes.add(e);
        }
        int inside = 0;
        int outside = 0;
        Set<Integer> buildingsChanged = new HashSet<>();
        for (int y = DemoPage.MAP_TOP; y < DemoPage.MAP_TOP + DemoPage.MAP_HEIGHT - 30; y++) { // above the scale bar
            for (int x = DemoPage.MAP_LEFT; x < DemoPage.MAP_LEFT + DemoPage.MAP_WIDTH; x++) {
                if (near.getRGB(x, y) == far.getRGB(x, y)) {
                    continue;
                }
                boolean in = false;
                for (int k = 0; k < boxes.size(); k++) {
                    if (boxes.get(k).contains(x + 0.5, y + 0.5)) {
                        in = true;
                        buildingsChanged.add(k);
                    }
                }
                if (in) {
                    inside++;
                } else {
                    outside++;
                }
            }
        }
        assertThat(inside).as("pixels that change where buildings are").isGreaterThan(500);
        assertThat(buildingsChanged.size()).as("buildings whose pixels change").isGreaterThan(chosen.size() / 2);
        assertThat(outside).as("pixels that change on the map away from any building").isZero();

        int header = 0;
        for (int y = 0; y < DemoPage.MAP_TOP; y++) {
            for (int x = 0; x < DemoPage.MAP_WIDTH; x++) {
                if (near.getRGB(x, y) != far.getRGB(x, y)) {
                    header++;
                }
            }
        }
        assertThat(header).as("the slider and the 1:T label move").isPositive();
    }

    private BufferedImage screenshot(Path html, String query, String name) throws IOException, InterruptedException {
        Path png = dir.resolve(name);
        Path profile = Files.createTempDirectory(dir, "chromium-profile");
        Path log = dir.resolve(name + ".log");
        List<String> cmd = List.of(CHROMIUM.toString(), "--headless", "--no-sandbox", "--disable-gpu",
                "--disable-quic", "--no-first-run", "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--hide-scrollbars", "--force-device-scale-factor=1",
                "--user-data-dir=" + profile, "--screenshot=" + png,
                "--window-size=" + DemoPage.MAP_WIDTH + "," + (DemoPage.MAP_TOP + DemoPage.MAP_HEIGHT + 40),
                html.toUri() + query);
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(log.toFile()).start();
        if (!p.waitFor(90, TimeUnit.SECONDS)) {
            p.descendants().forEach(ProcessHandle::destroyForcibly);
            p.destroyForcibly();
            throw new AssertionError("chromium did not finish in 90 s; its log: " + Files.readString(log));
        }
        assertThat(png).as("screenshot of " + query + "; chromium log: " + Files.readString(log)).isRegularFile();
        return ImageIO.read(new File(png.toString()));
    }
}
