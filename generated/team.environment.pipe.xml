<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Defence.environment" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="60.0" y="60.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="140.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="60.0" y="140.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="140.0" y="140.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="60.0" y="220.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="140.0" y="220.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="60.0" y="300.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="140.0" y="300.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="60.0" y="380.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="140.0" y="380.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="60.0" y="460.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="140.0" y="460.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInGoal">
 <graphics><position x="60.0" y="540.0"/></graphics>
 <name><value>predicate.Keeper.GKInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInGoal">
 <graphics><position x="140.0" y="540.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInCloseGoal">
 <graphics><position x="60.0" y="620.0"/></graphics>
 <name><value>predicate.Keeper.GKInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInCloseGoal">
 <graphics><position x="140.0" y="620.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPenaltyArea">
 <graphics><position x="60.0" y="700.0"/></graphics>
 <name><value>predicate.Keeper.GKInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInPenaltyArea">
 <graphics><position x="140.0" y="700.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInOffGoal">
 <graphics><position x="60.0" y="780.0"/></graphics>
 <name><value>predicate.Keeper.GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInOffGoal">
 <graphics><position x="140.0" y="780.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKClose2Ball">
 <graphics><position x="60.0" y="860.0"/></graphics>
 <name><value>predicate.Keeper.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKClose2Ball">
 <graphics><position x="140.0" y="860.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKHasBall">
 <graphics><position x="60.0" y="940.0"/></graphics>
 <name><value>predicate.Keeper.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKHasBall">
 <graphics><position x="140.0" y="940.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPosition">
 <graphics><position x="60.0" y="1020.0"/></graphics>
 <name><value>predicate.Keeper.GKInPosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInPosition">
 <graphics><position x="140.0" y="1020.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInPosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStopped">
 <graphics><position x="60.0" y="1100.0"/></graphics>
 <name><value>predicate.Keeper.GKStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKStopped">
 <graphics><position x="140.0" y="1100.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GameStart">
 <graphics><position x="60.0" y="1180.0"/></graphics>
 <name><value>predicate.Keeper.GameStart</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GameStart">
 <graphics><position x="140.0" y="1180.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GameStart</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GameOver">
 <graphics><position x="60.0" y="1260.0"/></graphics>
 <name><value>predicate.Keeper.GameOver</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GameOver">
 <graphics><position x="140.0" y="1260.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GameOver</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKSeeBall">
 <graphics><position x="60.0" y="1340.0"/></graphics>
 <name><value>predicate.Keeper.GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKSeeBall">
 <graphics><position x="140.0" y="1340.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefMarking">
 <graphics><position x="60.0" y="1420.0"/></graphics>
 <name><value>predicate.Back.DefMarking</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefMarking">
 <graphics><position x="140.0" y="1420.0"/></graphics>
 <name><value>predicate.NOT_Back.DefMarking</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefOpen">
 <graphics><position x="60.0" y="1500.0"/></graphics>
 <name><value>predicate.Back.DefOpen</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefOpen">
 <graphics><position x="140.0" y="1500.0"/></graphics>
 <name><value>predicate.NOT_Back.DefOpen</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefNoBall">
 <graphics><position x="60.0" y="1580.0"/></graphics>
 <name><value>predicate.Back.DefNoBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefNoBall">
 <graphics><position x="140.0" y="1580.0"/></graphics>
 <name><value>predicate.NOT_Back.DefNoBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefHasBall">
 <graphics><position x="60.0" y="1660.0"/></graphics>
 <name><value>predicate.Back.DefHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefHasBall">
 <graphics><position x="140.0" y="1660.0"/></graphics>
 <name><value>predicate.NOT_Back.DefHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefPassing">
 <graphics><position x="60.0" y="1740.0"/></graphics>
 <name><value>predicate.Back.DefPassing</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefPassing">
 <graphics><position x="140.0" y="1740.0"/></graphics>
 <name><value>predicate.NOT_Back.DefPassing</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="300.0" y="60.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentAttacks">
 <graphics><position x="380.0" y="60.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="300.0" y="140.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="380.0" y="140.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="300.0" y="220.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="380.0" y="220.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="300.0" y="300.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="380.0" y="300.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="300.0" y="380.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal">
 <graphics><position x="380.0" y="380.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal">
 <graphics><position x="300.0" y="460.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal">
 <graphics><position x="380.0" y="460.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal">
 <graphics><position x="300.0" y="540.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea">
 <graphics><position x="380.0" y="540.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal">
 <graphics><position x="300.0" y="620.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKLeavesPosition">
 <graphics><position x="380.0" y="620.0"/></graphics>
 <name><value>Keeper.GKLeavesPosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.BallMovesAwayFromGK">
 <graphics><position x="300.0" y="700.0"/></graphics>
 <name><value>Keeper.BallMovesAwayFromGK</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKStartsMoving">
 <graphics><position x="380.0" y="700.0"/></graphics>
 <name><value>Keeper.GKStartsMoving</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GameEnds">
 <graphics><position x="300.0" y="780.0"/></graphics>
 <name><value>Keeper.GameEnds</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKLosesSightOfBall">
 <graphics><position x="380.0" y="780.0"/></graphics>
 <name><value>Keeper.GKLosesSightOfBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKSeesBallAgain">
 <graphics><position x="300.0" y="860.0"/></graphics>
 <name><value>Keeper.GKSeesBallAgain</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.AttackerShakesOffMarker">
 <graphics><position x="380.0" y="860.0"/></graphics>
 <name><value>Back.AttackerShakesOffMarker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.MarkingEndsWithTheAttack">
 <graphics><position x="300.0" y="940.0"/></graphics>
 <name><value>Back.MarkingEndsWithTheAttack</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PassCollected">
 <graphics><position x="380.0" y="940.0"/></graphics>
 <name><value>Back.PassCollected</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ThrowReachesDefender">
 <graphics><position x="300.0" y="1020.0"/></graphics>
 <name><value>Back.ThrowReachesDefender</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ChanceToReceiveGone">
 <graphics><position x="380.0" y="1020.0"/></graphics>
 <name><value>Back.ChanceToReceiveGone</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderDispossessed">
 <graphics><position x="300.0" y="1100.0"/></graphics>
 <name><value>Back.DefenderDispossessed</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.125</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to OpponentAttacks" source="NOT_Keeper.GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to OpponentAttacks" source="NOT_Back.DefHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentAttacks to NOT_Keeper.GKHasBall" source="OpponentAttacks" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentAttacks to NOT_Back.DefHasBall" source="OpponentAttacks" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to OpponentShoots" source="NOT_Keeper.GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to OpponentShoots" source="NOT_Back.DefHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to NOT_Keeper.GKHasBall" source="OpponentShoots" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to NOT_Back.DefHasBall" source="OpponentShoots" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to BallReachesCloseGoal" source="NOT_Keeper.GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to NOT_Keeper.GKHasBall" source="BallReachesCloseGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to BallEntersGoal" source="NOT_Keeper.GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to NOT_Keeper.GKHasBall" source="BallEntersGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to BallClearedFromCloseGoal" source="NOT_Keeper.GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallClearedFromCloseGoal to NOT_Keeper.GKHasBall" source="BallClearedFromCloseGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to BallLeavesPenaltyArea" source="NOT_Keeper.GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to BallLeavesPenaltyArea" source="NOT_Back.DefHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to NOT_Keeper.GKHasBall" source="BallLeavesPenaltyArea" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to NOT_Back.DefHasBall" source="BallLeavesPenaltyArea" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to OpponentRecoversBall" source="NOT_Keeper.GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentRecoversBall to NOT_Keeper.GKHasBall" source="OpponentRecoversBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to CaughtBallStops" source="Keeper.GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CaughtBallStops to Keeper.GKHasBall" source="CaughtBallStops" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="Keeper.GKInGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to NOT_Keeper.GKInGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInCloseGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to NOT_Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="NOT_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInOffGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="Keeper.GKInOffGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to NOT_Keeper.GKInOffGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="NOT_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="Keeper.GKInGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to NOT_Keeper.GKInGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to NOT_Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="NOT_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInOffGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="Keeper.GKInOffGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to NOT_Keeper.GKInOffGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="NOT_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.GKLeavesPosition" source="NOT_Keeper.GKInGoal" target="Keeper.GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPosition to Keeper.GKLeavesPosition" source="Keeper.GKInPosition" target="Keeper.GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKLeavesPosition to NOT_Keeper.GKInGoal" source="Keeper.GKLeavesPosition" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKLeavesPosition to NOT_Keeper.GKInPosition" source="Keeper.GKLeavesPosition" target="NOT_Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.BallMovesAwayFromGK" source="NOT_Keeper.GKHasBall" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to Keeper.BallMovesAwayFromGK" source="NOT_BallStopped" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.BallMovesAwayFromGK" source="Keeper.GKClose2Ball" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_Keeper.GKHasBall" source="Keeper.BallMovesAwayFromGK" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_BallStopped" source="Keeper.BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_Keeper.GKClose2Ball" source="Keeper.BallMovesAwayFromGK" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to Keeper.GKStartsMoving" source="BallMoving2Goal" target="Keeper.GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStopped to Keeper.GKStartsMoving" source="Keeper.GKStopped" target="Keeper.GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStartsMoving to BallMoving2Goal" source="Keeper.GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStartsMoving to NOT_Keeper.GKStopped" source="Keeper.GKStartsMoving" target="NOT_Keeper.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GameStart to Keeper.GameEnds" source="Keeper.GameStart" target="Keeper.GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GameOver to Keeper.GameEnds" source="NOT_Keeper.GameOver" target="Keeper.GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GameEnds to Keeper.GameStart" source="Keeper.GameEnds" target="Keeper.GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GameEnds to Keeper.GameOver" source="Keeper.GameEnds" target="Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.GKLosesSightOfBall" source="NOT_Keeper.GKHasBall" target="Keeper.GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeeBall to Keeper.GKLosesSightOfBall" source="Keeper.GKSeeBall" target="Keeper.GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKLosesSightOfBall to NOT_Keeper.GKHasBall" source="Keeper.GKLosesSightOfBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKLosesSightOfBall to NOT_Keeper.GKSeeBall" source="Keeper.GKLosesSightOfBall" target="NOT_Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKSeeBall to Keeper.GKSeesBallAgain" source="NOT_Keeper.GKSeeBall" target="Keeper.GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeesBallAgain to Keeper.GKSeeBall" source="Keeper.GKSeesBallAgain" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefNoBall to Back.AttackerShakesOffMarker" source="Back.DefNoBall" target="Back.AttackerShakesOffMarker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefMarking to Back.AttackerShakesOffMarker" source="Back.DefMarking" target="Back.AttackerShakesOffMarker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.AttackerShakesOffMarker to Back.DefNoBall" source="Back.AttackerShakesOffMarker" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.AttackerShakesOffMarker to NOT_Back.DefMarking" source="Back.AttackerShakesOffMarker" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to Back.MarkingEndsWithTheAttack" source="NOT_BallInPenaltyArea" target="Back.MarkingEndsWithTheAttack"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefMarking to Back.MarkingEndsWithTheAttack" source="Back.DefMarking" target="Back.MarkingEndsWithTheAttack"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.MarkingEndsWithTheAttack to NOT_BallInPenaltyArea" source="Back.MarkingEndsWithTheAttack" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.MarkingEndsWithTheAttack to NOT_Back.DefMarking" source="Back.MarkingEndsWithTheAttack" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefNoBall to Back.PassCollected" source="NOT_Back.DefNoBall" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Back.PassCollected" source="NOT_Keeper.GKHasBall" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefPassing to Back.PassCollected" source="Back.DefPassing" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PassCollected to Back.DefNoBall" source="Back.PassCollected" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PassCollected to Keeper.GKHasBall" source="Back.PassCollected" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PassCollected to NOT_Back.DefPassing" source="Back.PassCollected" target="NOT_Back.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Back.ThrowReachesDefender" source="NOT_Keeper.GKHasBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallMoving2Goal to Back.ThrowReachesDefender" source="NOT_BallMoving2Goal" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.ThrowReachesDefender" source="NOT_Back.DefHasBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefOpen to Back.ThrowReachesDefender" source="Back.DefOpen" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefNoBall to Back.ThrowReachesDefender" source="Back.DefNoBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ThrowReachesDefender to NOT_Keeper.GKHasBall" source="Back.ThrowReachesDefender" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ThrowReachesDefender to NOT_BallMoving2Goal" source="Back.ThrowReachesDefender" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ThrowReachesDefender to Back.DefHasBall" source="Back.ThrowReachesDefender" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ThrowReachesDefender to NOT_Back.DefOpen" source="Back.ThrowReachesDefender" target="NOT_Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ThrowReachesDefender to NOT_Back.DefNoBall" source="Back.ThrowReachesDefender" target="NOT_Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Back.ChanceToReceiveGone" source="NOT_Keeper.GKHasBall" target="Back.ChanceToReceiveGone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefOpen to Back.ChanceToReceiveGone" source="Back.DefOpen" target="Back.ChanceToReceiveGone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ChanceToReceiveGone to NOT_Keeper.GKHasBall" source="Back.ChanceToReceiveGone" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ChanceToReceiveGone to NOT_Back.DefOpen" source="Back.ChanceToReceiveGone" target="NOT_Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefNoBall to Back.DefenderDispossessed" source="NOT_Back.DefNoBall" target="Back.DefenderDispossessed"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefHasBall to Back.DefenderDispossessed" source="Back.DefHasBall" target="Back.DefenderDispossessed"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderDispossessed to Back.DefNoBall" source="Back.DefenderDispossessed" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderDispossessed to NOT_Back.DefHasBall" source="Back.DefenderDispossessed" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
</net>
</pnml>
