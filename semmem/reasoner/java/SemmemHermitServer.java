// semmem: one HermiT JVM kept running, so that a memory pays the Java start-up and warm-up
// once, not once per classification (semmem/reasoner/server.py is the other side).
//
// Protocol, over standard input and output:
//   on start the server writes the line  "semmem-hermit <PROTOCOL>"
//   a request is one line: the arguments of HermiT's command line, separated by tabs
//   the reply is the line  "RESULT <exit status> <bytes of stdout> <bytes of stderr>",
//   then those bytes: what HermiT's command line printed, exactly as a process of its own
//   would have, and its exit status (1 with the stack trace when it threw, as the JVM does).
// The server ends at the end of its input (its owner closed it, or died), after an Error
// (the JVM may be in no state to go on), after IDLE seconds without a request, and, within
// OWNER_POLL_MS, when its owner (the process that started it) is gone, even while it reasons:
// a killed owner closes the input, but a request in progress would only read that after it.
//
// Build: make reasoner-server (javac --release 17 against owlready2's HermiT.jar).

import java.io.BufferedReader;
import java.io.ByteArrayOutputStream;
import java.io.FileDescriptor;
import java.io.FileOutputStream;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;

public final class SemmemHermitServer {
    static final String PROTOCOL = "1";

    static final long OWNER_POLL_MS = 200L;

    private static volatile long lastUsed = System.nanoTime();
    private static volatile boolean busy = false;

    private SemmemHermitServer() {
    }

    public static void main(String[] args) throws Exception {
        long idleSeconds = args.length > 0 ? Long.parseLong(args[0]) : 300L;
        OutputStream reply = new FileOutputStream(FileDescriptor.out);
        PrintStream sink = new PrintStream(OutputStream.nullOutputStream(), true, "UTF-8");
        System.setOut(sink);  // nothing but replies reaches the real standard output
        System.setErr(sink);
        startIdleWatch(idleSeconds);
        startOwnerWatch();
        reply.write(("semmem-hermit " + PROTOCOL + "\n").getBytes(StandardCharsets.UTF_8));
        reply.flush();
        BufferedReader in = new BufferedReader(new InputStreamReader(System.in,
                StandardCharsets.UTF_8));
        String line;
        while ((line = in.readLine()) != null) {
            busy = true;
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            PrintStream outStream = new PrintStream(out, true, "UTF-8");
            PrintStream errStream = new PrintStream(err, true, "UTF-8");
            System.setOut(outStream);
            System.setErr(errStream);
            int status = 0;
            boolean fatal = false;
            try {
                org.semanticweb.HermiT.cli.CommandLine.main(line.split("\t", -1));
            } catch (Throwable thrown) {
                status = 1;
                fatal = thrown instanceof Error;
                errStream.print("Exception in thread \"main\" ");
                thrown.printStackTrace(errStream);
            }
            outStream.flush();
            errStream.flush();
            System.setOut(sink);
            System.setErr(sink);
            byte[] o = out.toByteArray();
            byte[] e = err.toByteArray();
            reply.write(("RESULT " + status + " " + o.length + " " + e.length + "\n")
                    .getBytes(StandardCharsets.UTF_8));
            reply.write(o);
            reply.write(e);
            reply.flush();
            lastUsed = System.nanoTime();
            busy = false;
            if (fatal) {
                System.exit(3);
            }
        }
        System.exit(0);
    }

    private static void startOwnerWatch() {
        ProcessHandle owner = ProcessHandle.current().parent().orElse(null);
        if (owner == null) {
            return;
        }
        long ownerPid = owner.pid();
        Thread watch = new Thread(() -> {
            while (true) {
                try {
                    Thread.sleep(OWNER_POLL_MS);
                } catch (InterruptedException stopped) {
                    return;
                }
                long now = ProcessHandle.current().parent().map(ProcessHandle::pid).orElse(-1L);
                if (now != ownerPid || !owner.isAlive()) {
                    Runtime.getRuntime().halt(4);  // adopted by another process: owner gone
                }
            }
        }, "semmem-owner-watch");
        watch.setDaemon(true);
        watch.start();
    }

    private static void startIdleWatch(long idleSeconds) {
        Thread watch = new Thread(() -> {
            while (true) {
                try {
                    Thread.sleep(1000L);
                } catch (InterruptedException stopped) {
                    return;
                }
                if (!busy && System.nanoTime() - lastUsed > idleSeconds * 1_000_000_000L) {
                    System.exit(0);
                }
            }
        }, "semmem-idle-watch");
        watch.setDaemon(true);
        watch.start();
    }
}
