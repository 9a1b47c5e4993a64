package org.tafbm.cli;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.net.URISyntaxException;
import java.net.URL;
import java.nio.file.Path;
import java.util.List;
import org.tafbm.io.PairsCsv;

/** Runs the command line in-process with captured streams; finds the bundled data. */
final class Cli {
    private Cli() {
    }

    record Result(int code, String out, String err) {
        /** The non-empty lines of stderr. */
        List<String> errLines() {
            return err.lines().filter(l -> !l.isBlank()).toList();
        }
    }

    static Result run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = TafbmCli.execute(new PrintWriter(out, true), new PrintWriter(err, true), args);
        return new Result(code, out.toString(), err.toString());
    }

    /** A bundled data file as a path (the module's resources put ../data/nls-helsinki on the class path). */
    static Path bundled(String name) {
        URL url = Cli.class.getResource("/nls-helsinki/" + name);
        if (url == null) {
            throw new IllegalStateException("bundled file " + name + " is not on the class path");
        }
        try {
            return Path.of(url.toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    static Path pairs() {
        return bundled("pairs-50k.csv");
    }

    static Path gpkg() {
        return bundled("helsinki-50k.gpkg");
    }

    static List<PairsCsv.Row> pairRows() {
        return PairsCsv.read(pairs());
    }
}
