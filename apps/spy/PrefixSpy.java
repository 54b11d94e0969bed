/*
 * apps/spy/PrefixSpy.java - lcm-spy showing one robot of a fleet: only the
 * channels whose names start with a prefix (apps/lcm-spy.sh --channel-prefix).
 *
 *   java -cp lcm.jar:jchart2d.jar:imoabc-types.jar apps/spy/PrefixSpy.java URL PREFIX
 *
 * URL "" is LCM's default (LCM_DEFAULT_URL, else UDP multicast).
 *
 * Run as a source file (java 11+ compiles it on the fly; no build step).
 * LCM 1.3's lcm.spy.Spy takes no channel filter: its constructor subscribes
 * to every channel (subscribeAll) of the LCM it creates from the URL. So the
 * Spy is created on an empty in-process queue (memq://, where nothing is
 * published), and its LCM is replaced by one on URL that subscribes to
 * PREFIX.* only, with the Spy's own subscriber. Over tcpq the hub then
 * forwards only those channels. This reaches into two package-private
 * members of lcm.spy.Spy (the field lcm, the class Spy$MySubscriber), as
 * LCM 1.3.1 (Debian 12) has them; with another lcm.jar that lacks them it
 * stops with a message saying so. The prefix is checked by lcm-spy.sh
 * (letters, digits, _, - and /: nothing a regular expression reads).
 */

import java.awt.Frame;
import java.lang.reflect.Constructor;
import java.lang.reflect.Field;

import lcm.lcm.LCM;
import lcm.lcm.LCMSubscriber;

public class PrefixSpy {
    public static void main(String[] args) throws Exception {
        if (args.length != 2) {
            System.err.println("usage: PrefixSpy URL PREFIX");
            System.exit(2);
        }
        String url = args[0], prefix = args[1];
        Class<?> spyClass = Class.forName("lcm.spy.Spy");
        Field lcmField;
        Constructor<?> subscriberOf;
        try {
            lcmField = spyClass.getDeclaredField("lcm");
            subscriberOf = Class.forName("lcm.spy.Spy$MySubscriber").getDeclaredConstructor(spyClass);
        } catch (ReflectiveOperationException e) {
            System.err.println("lcm-spy.sh: this lcm.jar's lcm.spy.Spy is not LCM 1.3's (" + e
                               + "): --channel-prefix cannot filter it; run without it");
            System.exit(1);
            return;
        }
        lcmField.setAccessible(true);
        subscriberOf.setAccessible(true);

        Object spy = spyClass.getConstructor(String.class).newInstance("memq://");
        LCM quiet = (LCM) lcmField.get(spy);
        LCM lcm = url.isEmpty() ? new LCM() : new LCM(url);
        lcmField.set(spy, lcm);
        lcm.subscribe(prefix + ".*", (LCMSubscriber) subscriberOf.newInstance(spy));
        quiet.close();
        for (Frame f : Frame.getFrames()) {
            if ("LCM Spy".equals(f.getTitle())) {
                f.setTitle("LCM Spy: " + prefix + "*");
            }
        }
        System.err.println("lcm-spy.sh: showing the channels " + prefix + "* on "
                           + (url.isEmpty() ? "LCM's default URL" : url));
    }
}
