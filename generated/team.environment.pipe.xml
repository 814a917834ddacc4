<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Defence.environment" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="433.0" y="60.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="551.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="1059.0" y="60.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="1212.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="697.0" y="60.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="864.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="268.0" y="280.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="407.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="1298.0" y="280.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="1451.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="1838.0" y="280.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="1963.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInGoal">
 <graphics><position x="2914.0" y="500.0"/></graphics>
 <name><value>predicate.Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInGoal">
 <graphics><position x="3067.0" y="500.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInCloseGoal">
 <graphics><position x="2500.0" y="500.0"/></graphics>
 <name><value>predicate.Keeper.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInCloseGoal">
 <graphics><position x="2688.0" y="500.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPenaltyArea">
 <graphics><position x="2068.0" y="500.0"/></graphics>
 <name><value>predicate.Keeper.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInPenaltyArea">
 <graphics><position x="2270.0" y="500.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInOffGoal">
 <graphics><position x="1078.0" y="720.0"/></graphics>
 <name><value>predicate.Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInOffGoal">
 <graphics><position x="1252.0" y="720.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKClose2Ball">
 <graphics><position x="2028.0" y="720.0"/></graphics>
 <name><value>predicate.Keeper.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKClose2Ball">
 <graphics><position x="2209.0" y="720.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKHasBall">
 <graphics><position x="1464.0" y="720.0"/></graphics>
 <name><value>predicate.Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKHasBall">
 <graphics><position x="1624.0" y="720.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPosition">
 <graphics><position x="828.0" y="940.0"/></graphics>
 <name><value>predicate.Keeper.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInPosition">
 <graphics><position x="1009.0" y="940.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStopped">
 <graphics><position x="1733.0" y="940.0"/></graphics>
 <name><value>predicate.Keeper.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKStopped">
 <graphics><position x="1893.0" y="940.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GameStart">
 <graphics><position x="68.0" y="1498.0"/></graphics>
 <name><value>predicate.Keeper.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GameStart">
 <graphics><position x="642.0" y="1498.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GameOver">
 <graphics><position x="228.0" y="1498.0"/></graphics>
 <name><value>predicate.Keeper.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GameOver">
 <graphics><position x="381.0" y="1498.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKSeeBall">
 <graphics><position x="1248.0" y="940.0"/></graphics>
 <name><value>predicate.Keeper.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKSeeBall">
 <graphics><position x="1408.0" y="940.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefMarking">
 <graphics><position x="1548.0" y="1160.0"/></graphics>
 <name><value>predicate.Back.DefMarking</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefMarking">
 <graphics><position x="1701.0" y="1160.0"/></graphics>
 <name><value>predicate.NOT_Back.DefMarking</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefOpen">
 <graphics><position x="1188.0" y="1160.0"/></graphics>
 <name><value>predicate.Back.DefOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefOpen">
 <graphics><position x="1320.0" y="1160.0"/></graphics>
 <name><value>predicate.NOT_Back.DefOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefNoBall">
 <graphics><position x="1892.0" y="1160.0"/></graphics>
 <name><value>predicate.Back.DefNoBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefNoBall">
 <graphics><position x="2038.0" y="1160.0"/></graphics>
 <name><value>predicate.NOT_Back.DefNoBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefHasBall">
 <graphics><position x="1663.0" y="1380.0"/></graphics>
 <name><value>predicate.Back.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefHasBall">
 <graphics><position x="1816.0" y="1380.0"/></graphics>
 <name><value>predicate.NOT_Back.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefPassing">
 <graphics><position x="1997.0" y="1380.0"/></graphics>
 <name><value>predicate.Back.DefPassing</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefPassing">
 <graphics><position x="2150.0" y="1380.0"/></graphics>
 <name><value>predicate.NOT_Back.DefPassing</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="2123.0" y="390.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentAttacks">
 <graphics><position x="654.0" y="390.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="817.0" y="390.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="1153.0" y="390.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="508.0" y="390.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="678.0" y="170.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="313.0" y="390.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="1341.0" y="390.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="1529.0" y="390.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal">
 <graphics><position x="2588.0" y="610.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal">
 <graphics><position x="3475.0" y="610.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal">
 <graphics><position x="2131.0" y="610.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal">
 <graphics><position x="3936.0" y="610.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea">
 <graphics><position x="3014.0" y="610.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal">
 <graphics><position x="1698.0" y="610.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKLeavesPosition">
 <graphics><position x="933.0" y="610.0"/></graphics>
 <name><value>Keeper.GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.BallMovesAwayFromGK">
 <graphics><position x="2068.0" y="830.0"/></graphics>
 <name><value>Keeper.BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKStartsMoving">
 <graphics><position x="1908.0" y="390.0"/></graphics>
 <name><value>Keeper.GKStartsMoving</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GameEnds">
 <graphics><position x="108.0" y="1608.0"/></graphics>
 <name><value>Keeper.GameEnds</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKLosesSightOfBall">
 <graphics><position x="1118.0" y="830.0"/></graphics>
 <name><value>Keeper.GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKSeesBallAgain">
 <graphics><position x="1118.0" y="1050.0"/></graphics>
 <name><value>Keeper.GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.AttackerShakesOffMarker">
 <graphics><position x="1513.0" y="1270.0"/></graphics>
 <name><value>Back.AttackerShakesOffMarker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.MarkingEndsWithTheAttack">
 <graphics><position x="1368.0" y="170.0"/></graphics>
 <name><value>Back.MarkingEndsWithTheAttack</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PassCollected">
 <graphics><position x="898.0" y="1270.0"/></graphics>
 <name><value>Back.PassCollected</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ThrowReachesDefender">
 <graphics><position x="1757.0" y="1270.0"/></graphics>
 <name><value>Back.ThrowReachesDefender</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ChanceToReceiveGone">
 <graphics><position x="1341.0" y="830.0"/></graphics>
 <name><value>Back.ChanceToReceiveGone</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderDispossessed">
 <graphics><position x="1980.0" y="1270.0"/></graphics>
 <name><value>Back.DefenderDispossessed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.125</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1853.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1856.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2144.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2138.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1313.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1325.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2132.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2138.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2138.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2144.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1856.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1853.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2138.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2138.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1478.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1466.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to OpponentAttacks" source="NOT_Keeper.GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1631.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="790.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="790.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="790.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="790.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="672.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="669.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to OpponentAttacks" source="NOT_Back.DefHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1831.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1831.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="1831.0" y="1324.0" curvePoint="false"/>
 <arcpath id="003" x="1079.0" y="1324.0" curvePoint="false"/>
 <arcpath id="004" x="1079.0" y="1316.0" curvePoint="false"/>
 <arcpath id="005" x="1079.0" y="1262.0" curvePoint="false"/>
 <arcpath id="006" x="965.0" y="1206.0" curvePoint="false"/>
 <arcpath id="007" x="965.0" y="1152.0" curvePoint="false"/>
 <arcpath id="008" x="965.0" y="1096.0" curvePoint="false"/>
 <arcpath id="009" x="965.0" y="1042.0" curvePoint="false"/>
 <arcpath id="010" x="1235.0" y="986.0" curvePoint="false"/>
 <arcpath id="011" x="1235.0" y="932.0" curvePoint="false"/>
 <arcpath id="012" x="965.0" y="876.0" curvePoint="false"/>
 <arcpath id="013" x="965.0" y="822.0" curvePoint="false"/>
 <arcpath id="014" x="965.0" y="766.0" curvePoint="false"/>
 <arcpath id="015" x="965.0" y="712.0" curvePoint="false"/>
 <arcpath id="016" x="1149.0" y="656.0" curvePoint="false"/>
 <arcpath id="017" x="1149.0" y="602.0" curvePoint="false"/>
 <arcpath id="018" x="675.0" y="546.0" curvePoint="false"/>
 <arcpath id="019" x="675.0" y="492.0" curvePoint="false"/>
 <arcpath id="020" x="666.0" y="436.0" curvePoint="false"/>
 <arcpath id="021" x="669.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="879.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="873.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="430.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="430.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="591.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="591.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="678.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="669.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="283.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="286.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="660.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="669.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_Keeper.GKHasBall" source="OpponentAttacks" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="669.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="672.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="790.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="790.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="790.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="790.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1631.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1639.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_Back.DefHasBall" source="OpponentAttacks" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="669.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="666.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="675.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="675.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1149.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1149.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="965.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="965.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="965.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="965.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="1235.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="1235.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="965.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="965.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="965.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="965.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="1079.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="1079.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="1079.0" y="1324.0" curvePoint="false"/>
 <arcpath id="019" x="1831.0" y="1324.0" curvePoint="false"/>
 <arcpath id="020" x="1831.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="1831.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="669.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="672.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="581.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="581.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="390.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="390.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="703.4285714285714" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="712.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="669.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="666.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="425.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="422.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="712.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="706.8571428571429" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="500.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="500.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="601.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="601.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="823.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="832.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1978.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1972.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="841.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="832.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to OpponentShoots" source="NOT_Keeper.GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1639.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1139.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1139.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="930.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="930.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="835.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="832.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to OpponentShoots" source="NOT_Back.DefHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1831.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1825.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="1825.0" y="1320.0" curvePoint="false"/>
 <arcpath id="003" x="1069.0" y="1320.0" curvePoint="false"/>
 <arcpath id="004" x="1069.0" y="1316.0" curvePoint="false"/>
 <arcpath id="005" x="1069.0" y="1262.0" curvePoint="false"/>
 <arcpath id="006" x="895.0" y="1206.0" curvePoint="false"/>
 <arcpath id="007" x="895.0" y="1152.0" curvePoint="false"/>
 <arcpath id="008" x="895.0" y="1096.0" curvePoint="false"/>
 <arcpath id="009" x="895.0" y="1042.0" curvePoint="false"/>
 <arcpath id="010" x="1215.0" y="986.0" curvePoint="false"/>
 <arcpath id="011" x="1215.0" y="932.0" curvePoint="false"/>
 <arcpath id="012" x="895.0" y="876.0" curvePoint="false"/>
 <arcpath id="013" x="895.0" y="822.0" curvePoint="false"/>
 <arcpath id="014" x="895.0" y="766.0" curvePoint="false"/>
 <arcpath id="015" x="895.0" y="712.0" curvePoint="false"/>
 <arcpath id="016" x="535.0" y="656.0" curvePoint="false"/>
 <arcpath id="017" x="535.0" y="602.0" curvePoint="false"/>
 <arcpath id="018" x="535.0" y="546.0" curvePoint="false"/>
 <arcpath id="019" x="535.0" y="492.0" curvePoint="false"/>
 <arcpath id="020" x="829.0" y="436.0" curvePoint="false"/>
 <arcpath id="021" x="832.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1466.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1466.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="835.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="832.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="832.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="823.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="601.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="601.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="500.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="500.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="706.8571428571429" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="712.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="832.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="841.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1972.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1978.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_Keeper.GKHasBall" source="OpponentShoots" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="832.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="835.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="930.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="930.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1139.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1139.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1639.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1639.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_Back.DefHasBall" source="OpponentShoots" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="832.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="829.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="535.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="535.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="535.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="535.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="895.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="895.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="895.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="895.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="1215.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="1215.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="895.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="895.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="895.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="895.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="1069.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="1069.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="1069.0" y="1320.0" curvePoint="false"/>
 <arcpath id="019" x="1825.0" y="1320.0" curvePoint="false"/>
 <arcpath id="020" x="1825.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="1831.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="832.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="829.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1305.8" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1313.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1313.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1310.6" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1175.2" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1168.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1978.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1978.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1180.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1168.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to BallReachesCloseGoal" source="NOT_Keeper.GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1635.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="860.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="860.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="860.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="860.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="1168.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="1168.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1227.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1233.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="911.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="911.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="860.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="860.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="1165.6" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="1168.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="712.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="713.7142857142857" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="891.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="891.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="750.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="750.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="1156.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="1168.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1168.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1175.2" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1310.6" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1313.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1168.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1180.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1978.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1978.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_Keeper.GKHasBall" source="BallReachesCloseGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1168.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1168.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="860.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="860.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="860.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="860.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1635.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1639.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1168.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1160.8" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="790.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="790.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="901.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="901.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="1071.6" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="1074.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1168.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1170.4" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="930.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="930.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="930.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="930.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="885.0" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="879.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1313.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1301.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="530.2" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="523.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1978.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1966.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="535.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="523.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to BallEntersGoal" source="NOT_Keeper.GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1647.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1330.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1330.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="940.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="940.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="523.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="523.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="566.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="566.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="145.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="145.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="145.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="145.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="511.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="523.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1074.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1062.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="225.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="225.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="225.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="225.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="520.6" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="523.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="523.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="530.2" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1301.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1313.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="523.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="535.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1966.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1978.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_Keeper.GKHasBall" source="BallEntersGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="523.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="523.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="940.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="940.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1330.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1330.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1647.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1639.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="523.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="525.4" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="571.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="571.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="350.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="350.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="448.0" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="448.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="523.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="515.8" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="185.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="185.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="185.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="185.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="1221.0" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="1227.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1466.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1466.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="696.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="693.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to BallClearedFromCloseGoal" source="NOT_Keeper.GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1651.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1400.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1400.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="1000.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="1000.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="960.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="960.0" y="382.0" curvePoint="false"/>
 <arcpath id="008" x="611.0" y="326.0" curvePoint="false"/>
 <arcpath id="009" x="611.0" y="272.0" curvePoint="false"/>
 <arcpath id="010" x="690.0" y="216.0" curvePoint="false"/>
 <arcpath id="011" x="693.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="879.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="879.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="690.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="693.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1074.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1066.8" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="696.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="693.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="693.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="696.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1466.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1466.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_Keeper.GKHasBall" source="BallClearedFromCloseGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="693.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="690.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="611.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="611.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="960.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="960.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="1000.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="1000.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="1400.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="1400.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="1651.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="1639.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="693.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="684.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="710.2857142857143" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="712.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="693.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="702.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1227.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1227.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1466.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1454.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="340.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="328.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to BallLeavesPenaltyArea" source="NOT_Keeper.GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1627.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="640.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="640.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="640.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="640.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="331.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="328.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to BallLeavesPenaltyArea" source="NOT_Back.DefHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1831.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1819.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="310.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="310.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="310.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="310.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="310.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="310.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="310.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="310.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="310.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="310.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="310.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="310.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="310.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="310.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="310.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="310.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="325.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="328.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="422.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="419.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="334.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="328.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="712.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="700.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="316.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="328.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="328.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="340.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1454.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1466.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_Keeper.GKHasBall" source="BallLeavesPenaltyArea" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="328.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="331.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="640.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="640.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="640.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="640.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1627.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1639.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_Back.DefHasBall" source="BallLeavesPenaltyArea" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="328.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="325.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="310.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="310.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="310.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="310.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="310.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="310.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="310.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="310.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="310.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="310.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="310.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="310.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="310.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="310.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="310.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="310.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="1819.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="1831.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="328.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="328.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="280.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="283.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="328.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="322.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="105.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="105.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="105.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="105.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="867.0" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="879.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to OpponentRecoversBall" source="NOT_Keeper.GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1643.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1260.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1260.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="1260.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="1260.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="1356.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="1356.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1853.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1850.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1353.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1356.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_Keeper.GKHasBall" source="OpponentRecoversBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1356.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1356.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1260.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1260.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1260.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1260.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1643.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1639.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1356.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1359.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1984.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1978.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to CaughtBallStops" source="Keeper.GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1479.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1479.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1435.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1435.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="1435.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="1435.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="1544.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="1544.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1313.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1315.4" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1541.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1544.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to Keeper.GKHasBall" source="CaughtBallStops" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1544.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1544.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1435.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1435.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1435.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1435.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1479.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1479.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1544.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1547.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1472.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1466.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2043.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2040.6" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="2603.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="2603.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="712.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="720.5714285714286" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2300.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2300.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="2300.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="2300.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="2110.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="2110.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="2025.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="2025.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="2591.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="2603.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2285.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2282.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2603.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2603.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="Keeper.GKInGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2929.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2926.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2609.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2603.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2603.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2603.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2040.6" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2043.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2603.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2591.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2025.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2025.0" y="492.0" curvePoint="false"/>
 <arcpath id="004" x="2110.0" y="436.0" curvePoint="false"/>
 <arcpath id="005" x="2110.0" y="382.0" curvePoint="false"/>
 <arcpath id="006" x="2300.0" y="326.0" curvePoint="false"/>
 <arcpath id="007" x="2300.0" y="272.0" curvePoint="false"/>
 <arcpath id="008" x="2300.0" y="216.0" curvePoint="false"/>
 <arcpath id="009" x="2300.0" y="162.0" curvePoint="false"/>
 <arcpath id="010" x="720.5714285714286" y="106.0" curvePoint="false"/>
 <arcpath id="011" x="712.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2603.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2597.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2080.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2083.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to NOT_Keeper.GKInGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2603.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2615.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="3082.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="3082.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2043.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2050.2" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="3490.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="3490.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="712.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="724.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2415.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2415.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="2415.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="2415.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="2340.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="2340.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="3245.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="3245.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="3502.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="3490.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2285.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2294.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3484.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3490.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInCloseGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2515.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2518.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3490.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3490.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3490.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="3490.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2050.2" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2043.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3490.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="3502.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="3245.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="3245.0" y="492.0" curvePoint="false"/>
 <arcpath id="004" x="2340.0" y="436.0" curvePoint="false"/>
 <arcpath id="005" x="2340.0" y="382.0" curvePoint="false"/>
 <arcpath id="006" x="2415.0" y="326.0" curvePoint="false"/>
 <arcpath id="007" x="2415.0" y="272.0" curvePoint="false"/>
 <arcpath id="008" x="2415.0" y="216.0" curvePoint="false"/>
 <arcpath id="009" x="2415.0" y="162.0" curvePoint="false"/>
 <arcpath id="010" x="724.0" y="106.0" curvePoint="false"/>
 <arcpath id="011" x="712.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3490.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="3478.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2092.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2083.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to NOT_Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="NOT_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3490.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="3496.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2706.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2703.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2043.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2035.8" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="2152.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="2146.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="712.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="717.1428571428571" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2230.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2230.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="2230.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="2230.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="2100.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="2100.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="1940.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="1940.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="2140.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="2146.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2285.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2276.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2152.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2146.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInOffGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="Keeper.GKInOffGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1093.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1096.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="2140.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="2146.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2146.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2152.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2035.8" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2043.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2146.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2140.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="1940.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="1940.0" y="492.0" curvePoint="false"/>
 <arcpath id="004" x="2100.0" y="436.0" curvePoint="false"/>
 <arcpath id="005" x="2100.0" y="382.0" curvePoint="false"/>
 <arcpath id="006" x="2230.0" y="326.0" curvePoint="false"/>
 <arcpath id="007" x="2230.0" y="272.0" curvePoint="false"/>
 <arcpath id="008" x="2230.0" y="216.0" curvePoint="false"/>
 <arcpath id="009" x="2230.0" y="162.0" curvePoint="false"/>
 <arcpath id="010" x="717.1428571428571" y="106.0" curvePoint="false"/>
 <arcpath id="011" x="712.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2146.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2146.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2074.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2083.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to NOT_Keeper.GKInOffGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="NOT_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2146.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2146.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1270.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1267.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2043.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2055.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="3951.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="3951.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1074.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1086.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2485.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2485.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="2485.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="2485.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="2380.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="2380.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="3255.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="3255.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="3963.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="3951.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2703.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2712.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3945.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3951.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="Keeper.GKInGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2929.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2932.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3951.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3951.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3951.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="3951.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2055.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2043.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3951.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="3963.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="3255.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="3255.0" y="492.0" curvePoint="false"/>
 <arcpath id="004" x="2380.0" y="436.0" curvePoint="false"/>
 <arcpath id="005" x="2380.0" y="382.0" curvePoint="false"/>
 <arcpath id="006" x="2485.0" y="326.0" curvePoint="false"/>
 <arcpath id="007" x="2485.0" y="272.0" curvePoint="false"/>
 <arcpath id="008" x="2485.0" y="216.0" curvePoint="false"/>
 <arcpath id="009" x="2485.0" y="162.0" curvePoint="false"/>
 <arcpath id="010" x="1086.0" y="106.0" curvePoint="false"/>
 <arcpath id="011" x="1074.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3951.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="3939.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2524.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2515.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to NOT_Keeper.GKInGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3951.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="3957.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="3088.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="3082.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2043.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2045.4" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="3029.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="3029.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1074.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1081.2" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2340.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2340.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="2340.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="2340.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="2315.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="2315.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="2901.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="2901.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="3041.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="3029.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2703.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2700.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3035.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3029.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2083.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2086.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3017.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3029.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3029.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="3029.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2045.4" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2043.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3029.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="3041.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2901.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2901.0" y="492.0" curvePoint="false"/>
 <arcpath id="004" x="2315.0" y="436.0" curvePoint="false"/>
 <arcpath id="005" x="2315.0" y="382.0" curvePoint="false"/>
 <arcpath id="006" x="2340.0" y="326.0" curvePoint="false"/>
 <arcpath id="007" x="2340.0" y="272.0" curvePoint="false"/>
 <arcpath id="008" x="2340.0" y="216.0" curvePoint="false"/>
 <arcpath id="009" x="2340.0" y="162.0" curvePoint="false"/>
 <arcpath id="010" x="1081.2" y="106.0" curvePoint="false"/>
 <arcpath id="011" x="1074.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3029.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="3029.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2512.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2515.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to NOT_Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="NOT_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3029.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="3023.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2288.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2285.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2043.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2031.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1719.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1713.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1074.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1076.4" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1980.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1980.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="2113.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="2113.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="1699.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="1699.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="1870.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="1870.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="1707.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="1713.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2703.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2694.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1719.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1713.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInOffGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="Keeper.GKInOffGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1093.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1090.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1707.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1713.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1713.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1719.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2031.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2043.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1713.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1707.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="1870.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="1870.0" y="492.0" curvePoint="false"/>
 <arcpath id="004" x="1699.0" y="436.0" curvePoint="false"/>
 <arcpath id="005" x="1699.0" y="382.0" curvePoint="false"/>
 <arcpath id="006" x="2113.0" y="326.0" curvePoint="false"/>
 <arcpath id="007" x="2113.0" y="272.0" curvePoint="false"/>
 <arcpath id="008" x="1980.0" y="216.0" curvePoint="false"/>
 <arcpath id="009" x="1980.0" y="162.0" curvePoint="false"/>
 <arcpath id="010" x="1076.4" y="106.0" curvePoint="false"/>
 <arcpath id="011" x="1074.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1713.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1713.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2506.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2515.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to NOT_Keeper.GKInOffGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="NOT_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1713.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1713.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1264.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1267.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.GKLeavesPosition" source="NOT_Keeper.GKInGoal" target="Keeper.GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3082.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3076.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="948.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="948.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.GKLeavesPosition" source="Keeper.GKInPosition" target="Keeper.GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="843.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="843.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="825.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="825.0" y="822.0" curvePoint="false"/>
 <arcpath id="004" x="825.0" y="766.0" curvePoint="false"/>
 <arcpath id="005" x="825.0" y="712.0" curvePoint="false"/>
 <arcpath id="006" x="945.0" y="656.0" curvePoint="false"/>
 <arcpath id="007" x="948.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKLeavesPosition to NOT_Keeper.GKInGoal" source="Keeper.GKLeavesPosition" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="948.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="948.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="3076.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="3082.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKLeavesPosition to NOT_Keeper.GKInPosition" source="Keeper.GKLeavesPosition" target="NOT_Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="948.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="951.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1035.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1035.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="1035.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="1035.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="1024.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="1024.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.BallMovesAwayFromGK" source="NOT_Keeper.GKHasBall" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1651.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="2074.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="2083.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to Keeper.BallMovesAwayFromGK" source="NOT_BallStopped" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1978.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1990.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2450.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2450.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="3265.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="3265.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="4345.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="4345.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="2450.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="2450.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="2092.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="2083.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.BallMovesAwayFromGK" source="Keeper.GKClose2Ball" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2043.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2043.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="2080.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="2083.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_Keeper.GKHasBall" source="Keeper.BallMovesAwayFromGK" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2083.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2074.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1651.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1639.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_BallStopped" source="Keeper.BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2083.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2092.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="2450.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="2450.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="4345.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="4345.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="3265.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="3265.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="2450.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="2450.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="1990.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="1978.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_Keeper.GKClose2Ball" source="Keeper.BallMovesAwayFromGK" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2083.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2086.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="2224.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="2224.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to Keeper.GKStartsMoving" source="BallMoving2Goal" target="Keeper.GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1313.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1320.2" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1923.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1923.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStopped to Keeper.GKStartsMoving" source="Keeper.GKStopped" target="Keeper.GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1748.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1748.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="1730.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="1730.0" y="822.0" curvePoint="false"/>
 <arcpath id="004" x="1839.0" y="766.0" curvePoint="false"/>
 <arcpath id="005" x="1839.0" y="712.0" curvePoint="false"/>
 <arcpath id="006" x="2575.0" y="656.0" curvePoint="false"/>
 <arcpath id="007" x="2575.0" y="602.0" curvePoint="false"/>
 <arcpath id="008" x="1980.0" y="546.0" curvePoint="false"/>
 <arcpath id="009" x="1980.0" y="492.0" curvePoint="false"/>
 <arcpath id="010" x="1926.0" y="436.0" curvePoint="false"/>
 <arcpath id="011" x="1923.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStartsMoving to BallMoving2Goal" source="Keeper.GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1923.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1923.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1320.2" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1313.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStartsMoving to NOT_Keeper.GKStopped" source="Keeper.GKStartsMoving" target="NOT_Keeper.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1923.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1920.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1800.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1800.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1620.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1620.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1829.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1829.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="1620.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="1620.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="1908.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="1908.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GameStart to Keeper.GameEnds" source="Keeper.GameStart" target="Keeper.GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="1513.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="1544.0" curvePoint="false"/>
 <arcpath id="002" x="117.0" y="1600.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="1623.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GameOver to Keeper.GameEnds" source="NOT_Keeper.GameOver" target="Keeper.GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="396.0" y="1513.0" curvePoint="false"/>
 <arcpath id="001" x="396.0" y="1544.0" curvePoint="false"/>
 <arcpath id="002" x="129.0" y="1600.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="1623.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GameEnds to Keeper.GameStart" source="Keeper.GameEnds" target="Keeper.GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="1623.0" curvePoint="false"/>
 <arcpath id="001" x="117.0" y="1600.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="1544.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="1513.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GameEnds to Keeper.GameOver" source="Keeper.GameEnds" target="Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="1623.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="1600.0" curvePoint="false"/>
 <arcpath id="002" x="243.0" y="1544.0" curvePoint="false"/>
 <arcpath id="003" x="243.0" y="1513.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.GKLosesSightOfBall" source="NOT_Keeper.GKHasBall" target="Keeper.GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1633.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1133.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1133.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.GKLosesSightOfBall" source="Keeper.GKSeeBall" target="Keeper.GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1263.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1263.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="1130.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="1133.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKLosesSightOfBall to NOT_Keeper.GKHasBall" source="Keeper.GKLosesSightOfBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1133.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1133.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1633.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1639.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKLosesSightOfBall to NOT_Keeper.GKSeeBall" source="Keeper.GKLosesSightOfBall" target="NOT_Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1133.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1136.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1423.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKSeeBall to Keeper.GKSeesBallAgain" source="NOT_Keeper.GKSeeBall" target="Keeper.GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1423.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1136.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1133.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeesBallAgain to Keeper.GKSeeBall" source="Keeper.GKSeesBallAgain" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1133.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="1130.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="1263.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="1263.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="Back.DefNoBall to Back.AttackerShakesOffMarker" source="Back.DefNoBall" target="Back.AttackerShakesOffMarker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1907.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1904.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1534.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1528.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Back.DefMarking to Back.AttackerShakesOffMarker" source="Back.DefMarking" target="Back.AttackerShakesOffMarker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1563.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1563.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1522.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1528.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Back.AttackerShakesOffMarker to Back.DefNoBall" source="Back.AttackerShakesOffMarker" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1528.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1534.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="1904.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="1907.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="Back.AttackerShakesOffMarker to NOT_Back.DefMarking" source="Back.AttackerShakesOffMarker" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1528.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1528.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="1716.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="1716.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to Back.MarkingEndsWithTheAttack" source="NOT_BallInPenaltyArea" target="Back.MarkingEndsWithTheAttack"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="879.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="891.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1383.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1383.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefMarking to Back.MarkingEndsWithTheAttack" source="Back.DefMarking" target="Back.MarkingEndsWithTheAttack"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1563.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1563.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1545.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1545.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1643.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1643.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="1584.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="1584.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="1819.0" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="1819.0" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="1545.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="1545.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="1545.0" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="1545.0" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="1689.0" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="1689.0" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="1639.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="1639.0" y="272.0" curvePoint="false"/>
 <arcpath id="018" x="1386.0" y="216.0" curvePoint="false"/>
 <arcpath id="019" x="1383.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.MarkingEndsWithTheAttack to NOT_BallInPenaltyArea" source="Back.MarkingEndsWithTheAttack" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1383.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1383.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="891.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="879.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.MarkingEndsWithTheAttack to NOT_Back.DefMarking" source="Back.MarkingEndsWithTheAttack" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1383.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1380.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1629.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1629.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="1679.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1679.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="1475.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="1475.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="1475.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="1475.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="1809.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="1809.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="1574.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="1574.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="1633.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="1633.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="1475.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="1475.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="1716.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="1716.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefNoBall to Back.PassCollected" source="NOT_Back.DefNoBall" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2053.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="2047.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="922.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="913.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.PassCollected" source="NOT_Keeper.GKHasBall" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1627.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="905.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="905.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="1225.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="1225.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="905.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="905.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="905.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="905.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="904.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="913.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Back.DefPassing to Back.PassCollected" source="Back.DefPassing" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2012.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="2012.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="910.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="913.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Back.PassCollected to Back.DefNoBall" source="Back.PassCollected" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="913.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="916.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="1898.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="1907.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="Back.PassCollected to Keeper.GKHasBall" source="Back.PassCollected" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="913.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="910.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="1487.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="1487.0" y="1152.0" curvePoint="false"/>
 <arcpath id="004" x="1435.0" y="1096.0" curvePoint="false"/>
 <arcpath id="005" x="1435.0" y="1042.0" curvePoint="false"/>
 <arcpath id="006" x="1623.0" y="986.0" curvePoint="false"/>
 <arcpath id="007" x="1623.0" y="932.0" curvePoint="false"/>
 <arcpath id="008" x="1564.0" y="876.0" curvePoint="false"/>
 <arcpath id="009" x="1564.0" y="822.0" curvePoint="false"/>
 <arcpath id="010" x="1479.0" y="766.0" curvePoint="false"/>
 <arcpath id="011" x="1479.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Back.PassCollected to NOT_Back.DefPassing" source="Back.PassCollected" target="NOT_Back.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="913.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="916.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="2165.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="2165.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.ThrowReachesDefender" source="NOT_Keeper.GKHasBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1645.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1594.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1594.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="1653.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="1653.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="1580.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="1580.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="1879.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="1879.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="1774.4" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="1772.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to Back.ThrowReachesDefender" source="NOT_BallMoving2Goal" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1466.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1460.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="804.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="804.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="870.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="870.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1270.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1270.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1451.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1451.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1554.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1554.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1613.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1613.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1337.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1337.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="1477.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="1477.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="1769.6" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="1772.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.ThrowReachesDefender" source="NOT_Back.DefHasBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1831.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1837.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="1775.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="1772.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Back.DefOpen to Back.ThrowReachesDefender" source="Back.DefOpen" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1203.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1203.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1760.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1772.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Back.DefNoBall to Back.ThrowReachesDefender" source="Back.DefNoBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1907.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1910.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1779.2" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1772.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to NOT_Keeper.GKHasBall" source="Back.ThrowReachesDefender" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1772.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1774.4" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="1879.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="1879.0" y="1152.0" curvePoint="false"/>
 <arcpath id="004" x="1580.0" y="1096.0" curvePoint="false"/>
 <arcpath id="005" x="1580.0" y="1042.0" curvePoint="false"/>
 <arcpath id="006" x="1653.0" y="986.0" curvePoint="false"/>
 <arcpath id="007" x="1653.0" y="932.0" curvePoint="false"/>
 <arcpath id="008" x="1594.0" y="876.0" curvePoint="false"/>
 <arcpath id="009" x="1594.0" y="822.0" curvePoint="false"/>
 <arcpath id="010" x="1645.0" y="766.0" curvePoint="false"/>
 <arcpath id="011" x="1639.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to NOT_BallMoving2Goal" source="Back.ThrowReachesDefender" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1772.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1769.6" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="1477.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="1477.0" y="1152.0" curvePoint="false"/>
 <arcpath id="004" x="1337.0" y="1096.0" curvePoint="false"/>
 <arcpath id="005" x="1337.0" y="1042.0" curvePoint="false"/>
 <arcpath id="006" x="1613.0" y="986.0" curvePoint="false"/>
 <arcpath id="007" x="1613.0" y="932.0" curvePoint="false"/>
 <arcpath id="008" x="1554.0" y="876.0" curvePoint="false"/>
 <arcpath id="009" x="1554.0" y="822.0" curvePoint="false"/>
 <arcpath id="010" x="1451.0" y="766.0" curvePoint="false"/>
 <arcpath id="011" x="1451.0" y="712.0" curvePoint="false"/>
 <arcpath id="012" x="1270.0" y="656.0" curvePoint="false"/>
 <arcpath id="013" x="1270.0" y="602.0" curvePoint="false"/>
 <arcpath id="014" x="870.0" y="546.0" curvePoint="false"/>
 <arcpath id="015" x="870.0" y="492.0" curvePoint="false"/>
 <arcpath id="016" x="804.0" y="436.0" curvePoint="false"/>
 <arcpath id="017" x="804.0" y="382.0" curvePoint="false"/>
 <arcpath id="018" x="1460.0" y="326.0" curvePoint="false"/>
 <arcpath id="019" x="1466.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to Back.DefHasBall" source="Back.ThrowReachesDefender" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1772.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1769.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="1675.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="1678.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to NOT_Back.DefOpen" source="Back.ThrowReachesDefender" target="NOT_Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1772.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1764.8" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="1335.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="1335.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to NOT_Back.DefNoBall" source="Back.ThrowReachesDefender" target="NOT_Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1772.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1784.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="2053.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="2053.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.ChanceToReceiveGone" source="NOT_Keeper.GKHasBall" target="Back.ChanceToReceiveGone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1639.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1356.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1356.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="Back.DefOpen to Back.ChanceToReceiveGone" source="Back.DefOpen" target="Back.ChanceToReceiveGone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1203.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1203.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1317.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1317.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1593.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1593.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="1353.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="1356.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="Back.ChanceToReceiveGone to NOT_Keeper.GKHasBall" source="Back.ChanceToReceiveGone" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1356.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1356.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1639.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1639.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Back.ChanceToReceiveGone to NOT_Back.DefOpen" source="Back.ChanceToReceiveGone" target="NOT_Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1356.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1359.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1603.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1603.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="1327.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="1327.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="1335.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="1335.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefNoBall to Back.DefenderDispossessed" source="NOT_Back.DefNoBall" target="Back.DefenderDispossessed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2053.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="2059.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1998.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1995.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.DefenderDispossessed" source="Back.DefHasBall" target="Back.DefenderDispossessed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1678.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1681.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="1992.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="1995.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderDispossessed to Back.DefNoBall" source="Back.DefenderDispossessed" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1995.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1992.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="1916.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="1907.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderDispossessed to NOT_Back.DefHasBall" source="Back.DefenderDispossessed" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1995.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1998.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="1843.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="1831.0" y="1395.0" curvePoint="false"/>
</arc>
</net>
</pnml>
