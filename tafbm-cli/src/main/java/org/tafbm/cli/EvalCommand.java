package org.tafbm.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.tafbm.io.PairsCsv;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code tafbm eval}: the paper's Table 2 on a set of pairs. */
@Command(name = "eval", sortOptions = false,
        headerHeading = "%n", header = "Shape similarity of the morph to a and to b at each g (the paper's Table 2).",
        synopsisHeading = "%nUsage:%n  ", descriptionHeading = "%n",
        description = {
            "For each g, the mean similarity of the morph Mid to a (a_degree = 1 - TFD(a, Mid)) and to b"
                + " (b_degree = 1 - TFD(b, Mid)) over the pairs, as in Table 2 of Li, Li & Xie (2017), with the"
                + " scale 1:T_mid that g stands for under eq. 14. Without --pairs it uses the bundled NLS Helsinki"
                + " 1:50k pairs (CC BY 4.0, National Land Survey of Finland)."},
        optionListHeading = "%nOptions:%n",
        footerHeading = "%nExamples:%n",
        footer = {"  tafbm eval",
            "  tafbm eval --pairs pairs.csv --method linear --g 0.1:0.1:0.9 --json e.json"})
final class EvalCommand implements Callable<Integer> {
    static final String BUNDLED_PAIRS = "/nls-helsinki/pairs-50k.csv";

    @Spec
    CommandSpec spec;

    @Option(names = {"-h", "--help"}, usageHelp = true, order = 99, description = "Show this help and exit.")
    boolean help;

    @Option(names = "--pairs", order = 1, paramLabel = "FILE",
            description = "Pairs CSV (default: the bundled NLS Helsinki pairs).")
    Path pairs;

    @Mixin
    ScaleOptions scales;

    @Mixin
    MethodOptions method;

    @Option(names = "--json", order = 20, paramLabel = "FILE", description = "Also write the table as JSON.")
    Path json;

    @Override
    public Integer call() {
        ScaleOptions.Step[] steps = scales.steps("14000:4000:46000");
        method.strategy(spec.commandLine().getErr(), "eval");
        List<PairsCsv.Row> rows = pairs == null ? PairsCsv.readResource(EvalCommand.class, BUNDLED_PAIRS)
                : MorphCommand.readPairs(pairs);
        if (!Metrics.available() || rows.isEmpty() || steps.length == 0) {
            throw Metrics.notAvailable("the evaluation (org.tafbm.metrics.MorphEvaluation)");
        }
        return 0;
    }
}
