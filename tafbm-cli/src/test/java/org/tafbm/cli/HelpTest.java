package org.tafbm.cli;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class HelpTest {
    @Test
    void everyCommandHasHelp() {
        for (String cmd : new String[] {"morph", "tfd", "eval", "render", "demo"}) {
            Cli.Result r = Cli.run(cmd, "--help");
            assertThat(r.code()).as(cmd).isZero();
            assertThat(r.out()).as(cmd).contains("Usage:").contains("tafbm " + cmd).contains("--help");
            assertThat(r.err()).isEmpty();
        }
        Cli.Result morph = Cli.run("morph", "--help");
        assertThat(morph.out()).contains("'--g 0,0.05,1' is the THREE values").contains("START:STEP:END")
                .contains("--method=NAME").contains("tafbm, linear").contains("--match=overlap");
        Cli.Result top = Cli.run("--help");
        assertThat(top.code()).isZero();
        assertThat(top.out()).contains("morph").contains("tfd").contains("eval").contains("render").contains("demo");
        assertThat(Cli.run("--version").out()).startsWith("tafbm ");
    }

    @Test
    void noCommandIsOneLineAndExit2() {
        Cli.Result r = Cli.run();
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.errLines()).singleElement().asString().contains("a command is needed");
        r = Cli.run("frobnicate");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.errLines()).hasSize(1);
    }
}
